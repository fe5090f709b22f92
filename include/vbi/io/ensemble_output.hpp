#pragma once
/// \file
/// What `vbi ensemble` writes in its --out folder (docs/interface.md, "Study outputs"):
///   plan.json           the resolved keys of the plan (so --resume can refuse another plan's
///                       folder)
///   journal.jsonl       one line per finished sample, appended after every chunk
///   samples.csv         one row per sample: its coordinates (group, condition, replicate, one
///                       column per axis and per draw, vehicle, road class and seed, nominal and
///                       driven speed), one column per indicator, status, message
///   samples.units.json  unit, type and meaning of every samples.csv column
///   spectra.csv         long form: group, condition, signal, frequency_hz, mean, p05, p50, p95
///                       of the PSD over the replicates
///   power.csv           long form: group, signal, indicator, condition, n_crossings, AUC of the
///                       mean over n crossings with its CI, detection rate at the false-alarm rate
///   summary.json        per group, indicator and level: quantiles, AUC (directional and
///                       two-sided, with CI), paired fraction, crossings needed; numbers as numbers

#include <cstdint>
#include <string>
#include <vector>

#include "vbi/analysis/study.hpp"
#include "vbi/analysis/study_summary.hpp"
#include "vbi/analysis/study_table.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/journal.hpp"
#include "vbi/io/study_parameters.hpp"

namespace vbi {

/// The canonical plan text (JSON) of `config`.
std::string ensemble_plan_json(const Config& config);

/// One column of samples.csv, with its entry of samples.units.json.
struct SampleColumn {
  enum class Storage { text, integer, number };
  std::string name, unit;
  std::string type;  ///< integer, number or text (samples.units.json)
  std::string meaning;
  /// Where the values are: `texts` for values taken from the keys as the user wrote them (the
  /// condition and axis values, vehicle, road class; a `number` column of these holds the key's
  /// text) and for status and message, `integers` for indices and seeds, `numbers` for computed
  /// values (NaN: an empty field).
  Storage storage = Storage::number;
  std::vector<std::string> texts;
  std::vector<std::uint64_t> integers;
  std::vector<double> numbers;
};

/// The columns of samples.csv for `results` (one row per result, in the order given).
std::vector<SampleColumn> sample_columns(const Study& study, const StudyInput& input,
                                         const std::vector<SampleResult>& results);

/// summary.json's text (what write_study_outputs writes) for `summary` of `study`. It holds
/// nothing of the run itself (times, hosts: manifest.json), so that any split of the samples
/// gives the same bytes.
std::string summary_json(const Study& study, const StudySummary& summary);

/// What write_study_outputs wrote that a caller shows: summary.json's text and answer.md's.
struct StudyOutputTexts {
  std::string summary_json;
  std::string answer_markdown;
};

/// Writes samples.csv, samples.units.json, spectra.csv, power.csv, summary.json, answer.md and
/// answer.csv from the done samples of `table` (any subset of the plan: an interrupted run writes
/// what is done) and their spectra through `fetch` (called in index order); the statistics are
/// analysis/'s summarize(). samples.csv is streamed: memory does not grow with it.
StudyOutputTexts write_study_outputs(const std::string& folder, const Study& study,
                                const StudyInput& input, const StudyTable& table,
                                const SpectrumFetch& fetch, int n_threads = 0,
                                const ProgressCallback& progress = {});

}  // namespace vbi
