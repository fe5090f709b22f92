#pragma once
/// \file
/// The ensemble's journal (journal.jsonl): one JSON record per finished sample, appended and
/// fsynced after every chunk, read back by --resume. The one file a resumed run trusts, so it is
/// read defensively: every record carries its own checksum (`"crc32"`, its last member: the
/// CRC-32 of the line's bytes before `,"crc32":`), and every record is checked against the
/// plan's shape.

#include <cstddef>
#include <cstdint>
#include <functional>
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

/// Throws InputError(option, folder, ...) unless `folder` holds a plan.json equal to `plan_json`
/// (parsed strictly: an empty or garbage plan.json is no plan).
void check_plan_file(const std::string& folder, const std::string& plan_json,
                     const std::string& option);

/// What reading a journal found besides its valid records.
struct JournalReading {
  std::size_t n_records = 0;  ///< valid records, passed on
  std::size_t n_invalid = 0;  ///< lines that are no record of this plan (garbage, another shape)
  std::size_t n_damaged = 0;  ///< lines whose checksum fails or is missing: damaged records
  std::vector<std::uint64_t> damaged_lines;  ///< the first few of them, line numbers from 1
};

/// One line for the user on the damaged records of `reading` ("" when there are none):
/// "PATH: 2 records fail their checksum (damaged): lines 3, 9".
std::string damaged_records_note(const std::string& path, const JournalReading& reading);

/// Reads the journal file `path` line by line (a missing file has no records), calling
/// `record(result, spectra_file, spectra_row)` for each valid record: `spectra_file` is the
/// spectra store (a path relative to the journal's folder) holding the sample's spectra at
/// `spectra_row`, or empty when the record holds its spectra itself (result.psd). Invalid and
/// damaged lines are skipped (counted in the reading); a last line cut by a kill is cut back in
/// the file when `repair`. A journal none of whose lines carries a checksum (one written before
/// records had them) is refused: InputError naming the path (`option`: "--resume" when
/// `repair`, else "vbi merge").
JournalReading for_each_journal_record(
    const std::string& path, const JournalShape& shape, bool repair,
    const std::function<void(SampleResult&, const std::string&, std::uint64_t)>& record);

/// Appends `results` to the journal file `path`, fsynced. With `spectra_file` non-empty each
/// record names its spectra (row first_row + k of that store) instead of holding them.
void append_journal_file(const std::string& path, const std::vector<SampleResult>& results,
                         const std::string& spectra_file = {}, std::uint64_t first_row = 0);

/// For --resume: throws InputError("--resume", folder, ...) if the folder has no plan.json, an
/// unreadable one, or one of another plan; returns the finished samples of its journal. Invalid
/// and damaged lines and repeated indices are skipped (those samples run again); a last line cut
/// by a kill is cut back in the file.
std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       const JournalShape& shape);

/// Appends finished samples to the journal, fsynced, each line with its checksum. Non-finite
/// numbers are stored as "nan", "inf", "-inf" so that they read back.
void append_journal(const std::string& folder, const std::vector<SampleResult>& results);

}  // namespace vbi
