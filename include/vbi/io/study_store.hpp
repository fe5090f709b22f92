#pragma once
/// \file
/// Where a study's finished samples live in its --out folder (docs/interface.md, "Study
/// folders"), one store per writing process:
///   journal.jsonl, journal.rank<r>.jsonl   one line per finished sample: its scalars (status,
///                                          message, driven speed, draws, indicators) and where
///                                          its spectra are; appended and fsynced per chunk
///   spectra/<writer>.<session>.h5          the spectra (io/hdf5_store.hpp), a new file for
///                                          every session (a resumed run never appends to a file
///                                          a killed one left)
///   histories/<writer>.<session>.<k>.h5    the kept histories, when the plan keeps them
///                                          (io/history_store.hpp)
/// A sample counts as finished when its journal line is on disk; the line is written after its
/// spectra are flushed, so a kill at any moment loses at most the chunk being written, and a
/// journal line never points at spectra that are not there. collect_samples() reads every store
/// of one or more folders into the compact table the outputs are written from.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vbi/analysis/study_table.hpp"
#include "vbi/core/progress.hpp"
#include "vbi/io/hdf5_store.hpp"
#include "vbi/io/history_store.hpp"
#include "vbi/io/journal.hpp"

namespace vbi {

/// The journal's shape for `study` (what each record must hold).
JournalShape journal_shape(const Study& study);

/// One process's store in `folder`: the journal of `writer` ("main": journal.jsonl; "rank<r>":
/// journal.rank<r>.jsonl) and a new spectra file.
class StudyStoreWriter {
 public:
  /// `rows_per_chunk`: the samples a chunk of the run holds (Study::chunk_size), the spectra
  /// file's chunk rows.
  /// `histories`: how the kept histories are written (used when the plan keeps them).
  /// `spectra_compression`: the spectra file's deflate level, 0 (plain) to 9 (SpectraWriter).
  StudyStoreWriter(const std::string& folder, const std::string& writer, const Study& study,
                   std::size_t rows_per_chunk = 64, const HistoryOptions& histories = {},
                   int spectra_compression = 0);
  /// Appends finished samples: spectra written and flushed, the histories written and synced,
  /// then the journal lines fsynced.
  void append(const std::vector<SampleResult>& chunk);
  /// The spectra file's name relative to the folder (spectra/<writer>.<session>.h5).
  const std::string& spectra_name() const { return spectra_name_; }

 private:
  std::size_t rows_per_chunk_;
  int spectra_compression_;
  std::string journal_path_, spectra_name_, spectra_path_;
  std::vector<std::string> signals_;
  std::vector<double> frequency_hz_;
  std::unique_ptr<SpectraWriter> spectra_;
  std::unique_ptr<HistoryStoreWriter> histories_;  ///< when the plan keeps histories
};

/// Every finished sample in the stores of `folders` (in the order given; within a folder
/// journal.jsonl, then journal.rank<r>.jsonl by r). A sample found twice keeps its first ok
/// record. A record whose checksum fails, or whose spectra cannot be read (a missing file, one
/// without checksums, a row past its end, a row of another sample, a row whose chunk fails its
/// checksum) does not count: that sample runs again.
struct CollectedSamples {
  explicit CollectedSamples(const StudyPlan& plan) : table(plan) {}
  StudyTable table;
  std::vector<std::string> spectra_files;  ///< paths
  std::vector<std::uint32_t> file_of;      ///< by index: into spectra_files, or none
  std::vector<std::uint64_t> row_of;       ///< by index: the row in that file
  std::map<std::size_t, std::vector<std::vector<double>>> inline_psd;  ///< records holding psd
  std::size_t n_records = 0;          ///< valid journal records read
  std::size_t n_duplicates = 0;       ///< records of a sample already collected
  std::size_t n_unreadable = 0;       ///< records whose spectra could not be read
  std::size_t n_damaged = 0;          ///< records whose line or spectra row fails its checksum
  std::vector<std::string> problems;  ///< one line per unreadable spectra file, per journal or
                                      ///< spectra file with damaged records
  static constexpr std::uint32_t none = 0xffffffffu;
};
/// `repair`: cut back a last journal line cut by a kill (a folder this process will append to).
/// `verify`: read every spectra chunk once to verify its checksum, for folders that hold stores
/// of earlier sessions (a resumed folder, the folders of a merge): the outputs then read only rows
/// that passed. Without it (a folder this session wrote alone) a damaged chunk fails when the
/// outputs read it. Every journal line's checksum is verified either way.
/// `progress`: "reading the records", the records read of the plan's samples.
CollectedSamples collect_samples(const std::vector<std::string>& folders, const Study& study,
                                 bool repair, bool verify, const ProgressCallback& progress = {});

/// The spectra of collected samples, read on demand (one open reader a file): the
/// SpectrumFetch the summary reads them through.
class CollectedSpectra {
 public:
  CollectedSpectra(const CollectedSamples& samples, const Study& study);
  ~CollectedSpectra();
  const std::vector<double>* operator()(std::size_t index, std::size_t signal);

 private:
  const CollectedSamples& samples_;
  const Study& study_;
  std::vector<std::unique_ptr<SpectraReader>> readers_;
};

/// The journal files of `folder` in reading order.
std::vector<std::string> journal_files(const std::string& folder);

}  // namespace vbi
