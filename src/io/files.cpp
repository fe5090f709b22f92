#include "vbi/io/files.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vbi {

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
