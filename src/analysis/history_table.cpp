#include "vbi/analysis/history_table.hpp"

#include <stdexcept>

namespace vbi {

HistoryTable::HistoryTable(std::vector<std::string> columns, std::size_t reserve_rows)
    : columns_(std::move(columns)) {
  data_.reserve(reserve_rows * columns_.size());
}

double* HistoryTable::append_row() {
  data_.resize(data_.size() + columns_.size(), 0.0);
  return data_.data() + (n_rows_++) * columns_.size();
}

std::size_t HistoryTable::column_index(const std::string& name) const {
  for (std::size_t j = 0; j < columns_.size(); ++j)
    if (columns_[j] == name) return j;
  throw std::out_of_range("no column '" + name + "' in the history");
}

bool HistoryTable::has_column(const std::string& name) const {
  for (const std::string& c : columns_)
    if (c == name) return true;
  return false;
}

std::vector<double> HistoryTable::column(const std::string& name) const {
  const std::size_t j = column_index(name);
  std::vector<double> out(n_rows_);
  for (std::size_t i = 0; i < n_rows_; ++i) out[i] = (*this)(i, j);
  return out;
}

}  // namespace vbi
