#pragma once
/// \file
/// The spectra of a study's samples in HDF5 (docs/interface.md, "The spectra store"): one file a
/// writing process and session, `spectra/<writer>.h5`, laid out for h5py and pandas:
///   /index              uint64 [rows]            the global sample index of each row
///   /frequency_hz       float64 [bins]           the study's frequency grid
///   /psd/<signal>       float64 [rows × bins]    the sample's PSD of the signal [unit²/Hz];
///                                                NaN where the signal does not apply or the
///                                                sample failed
/// Datasets are chunked (as many rows as a run's chunk of samples, so that every append fills
/// whole chunks and no chunk is rewritten), /index deflated, /psd plain or shuffled and deflated,
/// and every chunk carries HDF5's Fletcher-32 checksum, which HDF5 verifies on every read: a
/// chunk whose bytes were overwritten fails to read instead of giving other numbers. Rows are
/// appended a chunk of samples at a time in the order the samples finished. The file is written in HDF5's
/// single-writer/multiple-reader mode and flushed after every chunk: a process killed at any
/// moment leaves a file whose flushed rows can be read (open it with SWMR read, as SpectraReader
/// does, or after `h5clear -s`). A resumed run writes a new file; it never appends to an old one.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "vbi/analysis/study.hpp"

namespace vbi {

class SpectraWriter {
 public:
  /// Creates `path` (refusing an existing one) for `signals` on the grid `frequency_hz`, in
  /// chunks of `rows_per_chunk` rows (the rows append() is given at a time). `compression`: the
  /// deflate level of the /psd datasets after the shuffle filter, 1 to 9; 0 stores them plain
  /// (`ensemble.spectra_compression`).
  SpectraWriter(const std::string& path, const std::vector<std::string>& signals,
                const std::vector<double>& frequency_hz, std::size_t rows_per_chunk = 64,
                int compression = 0);
  ~SpectraWriter();
  SpectraWriter(const SpectraWriter&) = delete;
  SpectraWriter& operator=(const SpectraWriter&) = delete;

  /// Appends one row per result (its spectra, NaN rows where it has none) and flushes the file
  /// to the system: when this returns, the rows survive the process. Returns the first row.
  std::uint64_t append(const std::vector<SampleResult>& results);
  std::uint64_t n_rows() const { return n_rows_; }
  const std::string& path() const { return path_; }

 private:
  struct Handles;
  std::unique_ptr<Handles> h_;
  std::string path_;
  std::size_t n_bins_;
  std::uint64_t n_rows_ = 0;
};

/// Reads rows of a spectra file, a block of rows at a time (a cache of one block per signal),
/// so that rows read in increasing order cost one decompression a chunk.
class SpectraReader {
 public:
  /// Opens `path` read-only (SWMR read: a file whose writer was killed opens too). Throws
  /// InputError naming the path when it is not a spectra file of `signals` on `n_bins` bins.
  SpectraReader(const std::string& path, const std::vector<std::string>& signals,
                std::size_t n_bins);
  ~SpectraReader();
  SpectraReader(const SpectraReader&) = delete;
  SpectraReader& operator=(const SpectraReader&) = delete;

  std::uint64_t n_rows() const { return n_rows_; }
  /// Whether /index and every /psd dataset carry Fletcher-32 checksums (a file of a vbi before
  /// the store's checksums does not: its rows cannot be verified).
  bool checksummed() const { return checksummed_; }
  /// The global sample index of each row; `unknown_index` for a row whose /index chunk fails
  /// its checksum.
  std::vector<std::uint64_t> indices() const;
  static constexpr std::uint64_t unknown_index = ~std::uint64_t{0};
  /// The rows, as ascending disjoint ranges [first, end), of which a stored chunk of some
  /// /psd dataset fails its checksum or cannot be read: every chunk is read once.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> damaged_rows() const;
  /// Row `row` of signal `signal` (n_bins values; NaN where there is no spectrum). Valid until
  /// the next call. InputError naming the file and the rows when their chunk fails its checksum.
  const std::vector<double>& row(std::uint64_t row, std::size_t signal);

 private:
  /// Reads rows [start, start + count) of signal `signal` into `values`; false if HDF5 cannot
  /// (a checksum that fails, a damaged chunk).
  bool read_rows(std::size_t signal, std::uint64_t start, std::uint64_t count,
                 std::vector<double>& values) const;

  struct Handles;
  std::unique_ptr<Handles> h_;
  std::string path_;
  std::vector<std::string> signals_;
  std::size_t n_bins_;
  bool checksummed_ = false;
  std::uint64_t n_rows_ = 0;
  std::uint64_t rows_per_block_ = 64;       ///< the file's chunk rows
  std::vector<std::uint64_t> block_start_;  ///< per signal: first row of the cached block
  std::vector<std::vector<double>> block_;  ///< per signal: the cached block
  std::vector<double> row_;
};

}  // namespace vbi
