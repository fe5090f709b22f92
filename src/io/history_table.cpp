#include "vbi/io/history_table.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("failed writing " + temporary);
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error("cannot rename " + temporary + " to " + path);
  }
}

void write_csv(const HistoryTable& table, const std::string& path) {
  std::string text;
  text.reserve(table.n_rows() * table.n_columns() * 24 + 256);
  for (std::size_t j = 0; j < table.n_columns(); ++j) {
    if (j) text += ',';
    text += table.columns()[j];
  }
  text += '\n';
  char buffer[32];
  for (std::size_t i = 0; i < table.n_rows(); ++i) {
    for (std::size_t j = 0; j < table.n_columns(); ++j) {
      if (j) text += ',';
      const auto r = std::to_chars(buffer, buffer + sizeof buffer, table(i, j));
      text.append(buffer, r.ptr);
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

}  // namespace vbi
