#pragma once
/// \file
/// The kept histories of a study's samples (`ensemble.keep_histories`; docs/interface.md, "Kept
/// histories"): the sensors' record of every finished sample, as the sample's own run saw it,
/// recorded by the thread that ran it. Two formats (`ensemble.history_format`):
///   hdf5 (default)  histories/<writer>.<session>.<chunk>.h5: one file per chunk of samples a
///                   process finished, each sample a dataset
///                     /sample_<index>   float64 [rows × columns], chunks of 1 024 rows,
///                                       shuffle + deflate (`ensemble.history_compression`),
///                                       attribute `columns` (the column names, strings) and
///                                       `index` (uint64, the global sample index)
///   csv             histories/sample_<index>.csv (the format before HDF5)
/// Each file is written whole under a temporary name, synced and renamed into place before the
/// chunk's journal lines are written: every sample the journal counts as finished has its whole
/// history on disk, and a kill leaves at most a temporary (`*.partial.*`, removed by the next
/// writer of that name). A sample run again after a kill (its journal line lost) may appear in
/// two files, with the same values: a sample's history depends only on the plan and its index.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/study.hpp"

namespace vbi {

enum class HistoryFormat { hdf5, csv };
const char* to_string(HistoryFormat format);  ///< hdf5, csv

/// How kept histories are written (`ensemble.history_format`, `ensemble.history_compression`).
struct HistoryOptions {
  HistoryFormat format = HistoryFormat::hdf5;
  int compression = 1;  ///< deflate level 0 (none) to 9 (hdf5 only)
  int n_threads = 0;    ///< that compress the chunks (0: OpenMP's default)
};

/// Writes the histories of `samples` (those that have one) to the HDF5 file `path`, atomically.
/// `compression`: deflate level 0 (none) to 9, after the shuffle filter; the chunks are
/// compressed on `n_threads` threads, then written by this one.
void write_history_file(const std::string& path, const std::vector<SampleResult>& samples,
                        int compression = 1, int n_threads = 1);

/// The global sample indices an HDF5 history file holds, in increasing order.
std::vector<std::size_t> history_file_indices(const std::string& path);
/// The history of sample `index` from the HDF5 history file `path`; InputError naming the file
/// when it is not there, or when its values fail their checksum (the dataset's `crc32`
/// attribute: zlib's CRC-32 of the values as little-endian float64, row by row; a history of a
/// vbi before the checksums has none and is read as it is).
HistoryTable read_history_file(const std::string& path, std::size_t index);

/// The history of sample `index` in the HDF5 history files of the study folder `folder`
/// (histories/*.h5): the first copy that passes its checksum; InputError naming the folder and
/// the index when none holds it, naming the file when every copy fails.
HistoryTable read_history(const std::string& folder, std::size_t index);

/// Which samples the HDF5 history files of `folders` hold intact (for --resume and vbi merge:
/// every history is read and checked once).
struct KeptHistories {
  std::vector<bool> intact;                     ///< by global index: a copy passes its checksum
  std::map<std::size_t, std::string> damaged;   ///< a sample without one: why its copy fails
  std::vector<std::string> unreadable;          ///< files that are no history file (one line each)
};
KeptHistories kept_histories(const std::vector<std::string>& folders, std::size_t n_samples);

/// `vbi merge`: the kept history files of `folders` into `out`/histories/, hard-linked where
/// the file system allows (else copied); HDF5 files renamed part<k>.<name> (k: the folder's
/// position, from 1), CSV files kept by name (a sample found twice keeps its first). Returns the
/// number of files.
std::size_t gather_histories(const std::vector<std::string>& folders, const std::string& out);

/// One process's kept histories in `folder` (histories/), as StudyStoreWriter appends them.
class HistoryStoreWriter {
 public:
  /// `writer` and `session` name the process's files (main.1, rank2.1, ...).
  HistoryStoreWriter(const std::string& folder, const std::string& writer, int session,
                     const HistoryOptions& options);
  /// Writes the histories of `chunk`, synced, before returning.
  void append(const std::vector<SampleResult>& chunk);

 private:
  std::string folder_, prefix_;
  HistoryFormat format_;
  int compression_, n_threads_;
  int n_files_ = 0;
};

}  // namespace vbi
