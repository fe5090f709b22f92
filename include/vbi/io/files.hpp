#pragma once
/// \file
/// Files written so that a reader never sees half of one: a temporary name, then a rename.

#include <functional>
#include <memory>
#include <string>

#include "vbi/analysis/history_table.hpp"

namespace vbi {

/// Writes `table` as CSV (header, then one row per line, `%.17g`-equivalent shortest
/// round-trip numbers) to `path` atomically, as write_file_atomically, streamed through a 1 MiB
/// buffer.
void write_csv(const HistoryTable& table, const std::string& path);

/// Writes `text` to `path` atomically: a temporary file of a name no other writer uses, fsynced,
/// renamed into place, the folder fsynced. On failure the old file is left as it was and an
/// InputError names the path and the system's reason (errno): exit 2, as for bad input.
void write_file_atomically(const std::string& path, const std::string& text);

/// fsync of the existing file `path`; of the folder that holds `path` (a rename into it is
/// durable once the folder is synced). An InputError names the path and the system's reason.
void sync_file(const std::string& path);
void sync_folder_of(const std::string& path);

/// Several outputs that appear together or not at all: each is written and synced under its
/// temporary name as it is added; commit() renames them all into place (in the order added, so
/// the last one, e.g. run.json, marks a complete set). Destroyed without commit(), it removes its
/// temporaries and leaves the folder as it was.
class OutputFiles {
 public:
  OutputFiles();
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  void add_text(const std::string& path, const std::string& text);
  void add_csv(const std::string& path, const HistoryTable& table);
  /// A file too large to hold as one string (samples.csv of 10^6 samples): `produce(write)`
  /// calls write(text) with successive pieces, which go to the file through a 1 MiB buffer.
  void add_streamed(
      const std::string& path,
      const std::function<void(const std::function<void(const std::string&)>&)>& produce);
  void commit();

 private:
  struct Pending;
  std::unique_ptr<Pending> pending_;
};

}  // namespace vbi
