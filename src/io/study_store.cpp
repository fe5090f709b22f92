#include "vbi/io/study_store.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "vbi/core/error.hpp"

namespace vbi {
namespace fs = std::filesystem;

JournalShape journal_shape(const Study& study) {
  const StudyPlan& plan = study.plan();
  return JournalShape{plan.n_samples(), plan.signals.size(), plan.indicators.size(),
                      plan.draws.size(), study.frequency_grid().size()};
}

StudyStoreWriter::StudyStoreWriter(const std::string& folder, const std::string& writer,
                                   const Study& study, std::size_t rows_per_chunk,
                                   const HistoryOptions& histories, int spectra_compression)
    : rows_per_chunk_(rows_per_chunk),
      spectra_compression_(spectra_compression),
      journal_path_((fs::path(folder) / (writer == "main" ? std::string("journal.jsonl")
                                                          : "journal." + writer + ".jsonl"))
                        .string()) {
  std::error_code ec;
  fs::create_directories(fs::path(folder) / "spectra", ec);
  if (ec) throw InputError("--out", folder, "cannot create its spectra/ folder: " + ec.message());
  // A new file for this session: the first unused number (created with the first chunk, so a
  // rank that gets no work leaves no file).
  int session = 1;
  for (;; ++session) {
    spectra_name_ = "spectra/" + writer + "." + std::to_string(session) + ".h5";
    if (!fs::exists(fs::path(folder) / spectra_name_, ec)) break;
  }
  spectra_path_ = (fs::path(folder) / spectra_name_).string();
  if (study.plan().keep_histories)
    histories_ = std::make_unique<HistoryStoreWriter>(folder, writer, session, histories);
  signals_ = study.plan().signals;
  frequency_hz_ = study.frequency_grid();
}

void StudyStoreWriter::append(const std::vector<SampleResult>& chunk) {
  if (chunk.empty()) return;
  if (!spectra_)
    spectra_ = std::make_unique<SpectraWriter>(spectra_path_, signals_, frequency_hz_,
                                               rows_per_chunk_, spectra_compression_);
  const std::uint64_t first = spectra_->append(chunk);
  if (histories_) histories_->append(chunk);
  append_journal_file(journal_path_, chunk, spectra_name_, first);
}

std::vector<std::string> journal_files(const std::string& folder) {
  std::vector<std::pair<long, std::string>> ranks;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("journal.rank", 0) != 0 || entry.path().extension() != ".jsonl") continue;
    const std::string number = name.substr(12, name.size() - 12 - 6);
    if (number.empty() || number.size() > 9 ||
        !std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    ranks.emplace_back(std::stol(number), entry.path().string());
  }
  std::sort(ranks.begin(), ranks.end());
  std::vector<std::string> files{(fs::path(folder) / "journal.jsonl").string()};
  for (const auto& [rank, path] : ranks) files.push_back(path);
  return files;
}

namespace {

/// "0-63, 128-191": row ranges [first, end) for a note.
std::string row_ranges(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& ranges) {
  std::string text;
  for (const auto& [first, end] : ranges)
    text += (text.empty() ? "" : ", ") + std::to_string(first) +
            (end - first > 1 ? "-" + std::to_string(end - 1) : "");
  return text;
}

/// The rows of `index` that have no index (their /index chunk fails its checksum), as ranges.
std::vector<std::pair<std::uint64_t, std::uint64_t>> rows_without_index(
    const std::vector<std::uint64_t>& index) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  for (std::uint64_t row = 0; row < index.size(); ++row) {
    if (index[row] != SpectraReader::unknown_index) continue;
    if (!ranges.empty() && ranges.back().second == row)
      ++ranges.back().second;
    else
      ranges.emplace_back(row, row + 1);
  }
  return ranges;
}

/// `ranges` sorted and joined where they overlap or touch.
std::vector<std::pair<std::uint64_t, std::uint64_t>> disjoint(
    std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges) {
  std::sort(ranges.begin(), ranges.end());
  std::vector<std::pair<std::uint64_t, std::uint64_t>> joined;
  for (const auto& range : ranges)
    if (!joined.empty() && range.first <= joined.back().second)
      joined.back().second = std::max(joined.back().second, range.second);
    else
      joined.push_back(range);
  return joined;
}

}  // namespace

CollectedSamples collect_samples(const std::vector<std::string>& folders, const Study& study,
                                 bool repair, bool verify, const ProgressCallback& progress) {
  const StudyPlan& plan = study.plan();
  const JournalShape shape = journal_shape(study);
  CollectedSamples c(plan);
  c.file_of.assign(plan.n_samples(), CollectedSamples::none);
  c.row_of.assign(plan.n_samples(), 0);
  // Each spectra file's /index, read once: a record's row must hold its own sample; and, when
  // verifying, the rows whose chunks fail their checksum.
  std::map<std::string, std::uint32_t> file_number;
  std::vector<std::vector<std::uint64_t>> file_index;
  std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> file_damage;
  const auto spectra_file = [&](const std::string& path) -> std::uint32_t {
    const auto found = file_number.find(path);
    if (found != file_number.end()) return found->second;
    const auto number = static_cast<std::uint32_t>(c.spectra_files.size());
    c.spectra_files.push_back(path);
    file_index.emplace_back();
    file_damage.emplace_back();
    try {
      SpectraReader reader(path, plan.signals, study.frequency_grid().size());
      if (!reader.checksummed()) {
        c.problems.push_back(path + ": its rows carry no checksums (a store of a vbi before the "
                                    "store's checksums): its samples do not count");
      } else {
        file_index.back() = reader.indices();
        auto damage = rows_without_index(file_index.back());
        if (verify) {
          const auto psd_damage = reader.damaged_rows();
          damage.insert(damage.end(), psd_damage.begin(), psd_damage.end());
          damage = disjoint(std::move(damage));
        }
        if (!damage.empty())
          c.problems.push_back(path + ": rows " + row_ranges(damage) +
                               " fail their checksum (damaged)");
        file_damage.back() = std::move(damage);
      }
    } catch (const std::exception& e) {
      c.problems.push_back(e.what());
    }
    file_number[path] = number;
    return number;
  };
  const auto damaged_row = [&](std::uint32_t file, std::uint64_t row) {
    const auto& damage = file_damage[file];
    const auto after = std::upper_bound(
        damage.begin(), damage.end(), row,
        [](std::uint64_t r, const std::pair<std::uint64_t, std::uint64_t>& d) { return r < d.first; });
    return after != damage.begin() && row < std::prev(after)->second;
  };
  for (const std::string& folder : folders)
    for (const std::string& journal : journal_files(folder)) {
      const JournalReading reading = for_each_journal_record(
          journal, shape, repair,
          [&](SampleResult& r, const std::string& spectra, std::uint64_t row) {
            ++c.n_records;
            if (progress && c.n_records % 4096 == 0)
              progress("reading the records", c.n_records, plan.n_samples());
            std::uint32_t file = CollectedSamples::none;
            if (!spectra.empty()) {
              file = spectra_file((fs::path(folder) / spectra).string());
              if (damaged_row(file, row)) {
                ++c.n_damaged;
                return;
              }
              const auto& index = file_index[file];
              if (row >= index.size() || index[row] != r.index) {
                ++c.n_unreadable;
                return;
              }
            }
            const bool was_done = c.table.done(r.index);
            if (!c.table.add(r)) {
              ++c.n_duplicates;
              return;
            }
            if (was_done) ++c.n_duplicates;
            c.file_of[r.index] = file;
            c.row_of[r.index] = row;
            if (file == CollectedSamples::none)
              c.inline_psd[r.index] = std::move(r.psd);
            else
              c.inline_psd.erase(r.index);
          });
      c.n_damaged += reading.n_damaged;
      const std::string note = damaged_records_note(journal, reading);
      if (!note.empty()) c.problems.push_back(note);
    }
  if (progress) progress("reading the records", plan.n_samples(), plan.n_samples());
  return c;
}

CollectedSpectra::CollectedSpectra(const CollectedSamples& samples, const Study& study)
    : samples_(samples), study_(study), readers_(samples.spectra_files.size()) {}

CollectedSpectra::~CollectedSpectra() = default;

const std::vector<double>* CollectedSpectra::operator()(std::size_t index, std::size_t signal) {
  const std::uint32_t file = samples_.file_of[index];
  if (file == CollectedSamples::none) {
    const auto found = samples_.inline_psd.find(index);
    if (found == samples_.inline_psd.end() || signal >= found->second.size() ||
        found->second[signal].empty())
      return nullptr;
    return &found->second[signal];
  }
  if (!readers_[file])
    readers_[file] = std::make_unique<SpectraReader>(
        samples_.spectra_files[file], study_.plan().signals, study_.frequency_grid().size());
  const std::vector<double>& row = readers_[file]->row(samples_.row_of[index], signal);
  // A NaN row: the signal does not apply in the sample's cell.
  if (row.empty() || std::isnan(row.front())) return nullptr;
  return &row;
}

}  // namespace vbi
