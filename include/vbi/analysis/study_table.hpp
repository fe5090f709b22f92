#pragma once
/// \file
/// The per-sample scalars of a study, held compactly: what the summary and samples.csv need
/// (status, driven speed, draws, indicators), ~8 bytes a value and no spectra. A study of 10^6
/// samples with six indicator columns holds ~70 MB here; its spectra (several GB) are streamed
/// from their store (io/hdf5_store) when the summary needs them, one sample at a time.
///
/// Indices are global (analysis/study_plan.hpp: index = cell·replicates + replicate), so the
/// samples of one cell are contiguous and a cell's indicator values are stored by replicate.

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "vbi/analysis/study.hpp"

namespace vbi {

class StudyTable {
 public:
  explicit StudyTable(const StudyPlan& plan);

  /// Records a finished sample (ok or failed). A sample recorded twice keeps its first record,
  /// unless that one failed and the new one is ok (a rerun of a failed sample). Returns whether
  /// the table changed.
  bool add(const SampleResult& r);

  std::size_t n_samples() const { return status_.size(); }
  std::size_t n_done() const { return n_done_; }
  bool done(std::size_t index) const { return status_[index] != 0; }
  SampleStatus status(std::size_t index) const;
  /// Whether any sample of cell `cell` is done (its values are allocated).
  bool cell_seen(std::size_t cell) const { return !values_[cell].empty(); }
  /// The indicator values of a cell's replicates for plan column `column` (signal-major, as
  /// SampleResult::indicators); NaN where a sample is not done or failed. cell_seen(cell) first.
  const std::vector<double>& values(std::size_t cell, std::size_t column) const {
    return values_[cell][column];
  }
  /// The sample as it was recorded, without its spectra (SampleResult::psd empty).
  SampleResult result(std::size_t index) const;

 private:
  std::size_t n_columns_, n_draws_, replicates_, n_done_ = 0;
  std::vector<std::uint8_t> status_;  ///< by index: 0 not done, 1 ok, 2 failed
  std::vector<double> driven_speed_;  ///< by index [m/s]
  std::vector<double> draws_;         ///< index · n_draws + draw (NaN: not drawn)
  std::vector<std::vector<std::vector<double>>> values_;  ///< [cell][column][replicate], ok only
  /// A failed sample's message and the indicator values it reached (samples.csv shows them).
  struct Failure {
    std::string message;
    std::vector<double> indicators;
  };
  std::map<std::size_t, Failure> failures_;
};

/// The spectrum of plan signal `signal` of an ok sample `index`, or nullptr if the sample has
/// none (the signal does not apply in its cell). The pointer stays valid until the next call.
using SpectrumFetch = std::function<const std::vector<double>*(std::size_t index, std::size_t signal)>;

}  // namespace vbi
