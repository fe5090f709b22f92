#pragma once
/// \file
/// Files written so that a reader never sees half of one: a temporary name, then a rename.

#include <string>

#include "vbi/analysis/history_table.hpp"

namespace vbi {

/// Writes `table` as CSV (header, then one row per line, `%.17g`-equivalent shortest
/// round-trip numbers) to `path` atomically: a temporary file renamed into place.
void write_csv(const HistoryTable& table, const std::string& path);

/// Writes `text` to `path` atomically (temporary file + rename). Throws std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace vbi
