#pragma once
/// \file
/// The ensemble's journal (journal.jsonl): one JSON record per finished sample, appended and
/// fsynced after every chunk, read back by --resume. The one file a resumed run trusts, so it is
/// read defensively: every record is checked against the plan's shape.

#include <cstddef>
#include <string>
#include <vector>

#include "vbi/analysis/study.hpp"

namespace vbi {

/// What a journal record of this plan must hold.
struct JournalShape {
  std::size_t n_samples = 0;  ///< indices are below this
  std::size_t n_signals = 0;     ///< psd has this many entries
  std::size_t n_indicators = 0;  ///< indicators has n_signals × this many entries
  std::size_t n_draws = 0;       ///< draws has this many entries (a failed sample: or none)
  std::size_t n_bins = 0;        ///< a psd entry is empty or has this many values
};

/// For --resume: throws InputError("--resume", folder, ...) if the folder has no plan.json, an
/// unreadable one, or one of another plan; returns the finished samples of its journal. Invalid
/// lines and repeated indices are skipped (those samples run again); a last line cut by a kill is
/// cut back in the file.
std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       const JournalShape& shape);

/// Appends finished samples to the journal, fsynced. Non-finite numbers are stored as "nan",
/// "inf", "-inf" so that they read back.
void append_journal(const std::string& folder, const std::vector<SampleResult>& results);

}  // namespace vbi
