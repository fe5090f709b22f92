#pragma once
/// \file
/// Time histories: named columns, rows preallocated so that recording inside the time loop
/// allocates nothing. (Written as CSV by io/files.hpp.)

#include <string>
#include <vector>

namespace vbi {

class HistoryTable {
 public:
  HistoryTable(std::vector<std::string> columns, std::size_t reserve_rows);
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t n_rows() const { return n_rows_; }
  std::size_t n_columns() const { return columns_.size(); }
  /// Appends a row and returns a pointer to its n_columns() values (no allocation while within
  /// the reserved rows).
  double* append_row();
  double operator()(std::size_t row, std::size_t column) const {
    return data_[row * columns_.size() + column];
  }
  double& operator()(std::size_t row, std::size_t column) {
    return data_[row * columns_.size() + column];
  }
  /// The values, row after row (n_rows() × n_columns()).
  const double* data() const { return data_.data(); }
  /// The column named `name` as a vector; throws std::out_of_range if there is none.
  std::vector<double> column(const std::string& name) const;
  std::size_t column_index(const std::string& name) const;
  bool has_column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
  std::size_t n_rows_ = 0;
};

}  // namespace vbi
