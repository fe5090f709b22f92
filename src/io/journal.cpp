#include "vbi/io/journal.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {
using json = nlohmann::ordered_json;
}  // namespace

namespace {

/// A record's checksum is its line's last member, `,"crc32":"<8 lower-case hex digits>"}`: the
/// CRC-32 (zlib's) of the bytes before it. Over the text, not the parsed values, so that any
/// edited byte (a digit, a repeated key, white space) fails it, and a line is checked before it is
/// parsed.
constexpr char checksum_member[] = ",\"crc32\":\"";
constexpr std::size_t checksum_member_size = sizeof checksum_member - 1;
constexpr std::size_t checksum_tail_size = checksum_member_size + 8 + 2;  // + hex + "}

std::uint32_t text_crc32(const char* data, std::size_t size) {
  return static_cast<std::uint32_t>(
      crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(data), size));
}

/// `object` (a JSON object's text, `{...}`) with its checksum as the last member.
std::string with_checksum(std::string object) {
  object.pop_back();  // the closing brace
  char tail[checksum_tail_size + 1];
  std::snprintf(tail, sizeof tail, "%s%08" PRIx32 "\"}", checksum_member,
                text_crc32(object.data(), object.size()));
  return object + tail;
}

enum class LineCheck { valid, missing, failed };

/// Whether `line` ends in a checksum member and the checksum holds.
LineCheck check_line(const std::string& line) {
  if (line.size() < checksum_tail_size + 1 || line.back() != '}' ||
      line.compare(line.size() - checksum_tail_size, checksum_member_size, checksum_member) != 0)
    return line.find(checksum_member) == std::string::npos ? LineCheck::missing
                                                            : LineCheck::failed;
  const std::size_t body = line.size() - checksum_tail_size;
  std::uint32_t stored = 0;
  for (std::size_t k = body + checksum_member_size; k < line.size() - 2; ++k) {
    const char c = line[k];
    const int digit = c >= '0' && c <= '9' ? c - '0' : (c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1);
    if (digit < 0) return LineCheck::failed;
    stored = stored << 4 | static_cast<std::uint32_t>(digit);
  }
  if (line[line.size() - 2] != '"') return LineCheck::failed;
  return stored == text_crc32(line.data(), body) ? LineCheck::valid : LineCheck::failed;
}

/// JSON has no NaN or infinity: the journal writes them as the strings "nan", "inf", "-inf" so
/// that every value reads back as it was.
json journal_number(double x) {
  if (std::isfinite(x)) return json(x);
  return json(std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf"));
}

bool read_journal_number(const json& j, double& x) {
  if (j.is_number()) {
    x = j.get<double>();
    return true;
  }
  if (!j.is_string()) return false;
  const std::string s = j.get<std::string>();
  if (s == "nan")
    x = std::nan("");
  else if (s == "inf")
    x = std::numeric_limits<double>::infinity();
  else if (s == "-inf")
    x = -std::numeric_limits<double>::infinity();
  else
    return false;
  return true;
}

/// One journal line as a result, or false if the line is not a valid record of this plan.
bool parse_journal_line(const std::string& line, const JournalShape& shape, SampleResult& r,
                        std::string& spectra_file, std::uint64_t& spectra_row) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  const auto field = [&](const char* name) -> const json* {
    const auto it = j.find(name);
    return it == j.end() ? nullptr : &*it;
  };
  const json *index = field("index"), *status = field("status"), *message = field("message"),
             *speed = field("speed"), *indicators = field("indicators"),
             *draws = field("draws"), *psd = field("psd"), *spectra = field("spectra");
  if (!index || !index->is_number_unsigned() || !status || !status->is_string() || !message ||
      !message->is_string() || !speed || !indicators || !indicators->is_array() || !draws ||
      !draws->is_array())
    return false;
  // The spectra: in the record (psd), or a reference to a row of a spectra store.
  spectra_file.clear();
  spectra_row = 0;
  if (spectra) {
    if (psd || !spectra->is_array() || spectra->size() != 2 || !(*spectra)[0].is_string() ||
        !(*spectra)[1].is_number_unsigned())
      return false;
    spectra_file = (*spectra)[0].get<std::string>();
    spectra_row = (*spectra)[1].get<std::uint64_t>();
    // A name inside the folder's spectra/ store, never a path elsewhere.
    if (spectra_file.rfind("spectra/", 0) != 0 || spectra_file.find("..") != std::string::npos ||
        spectra_file.size() > 200)
      return false;
  } else if (!psd || !psd->is_array()) {
    return false;
  }
  r.index = index->get<std::size_t>();
  if (r.index >= shape.n_samples) return false;
  const std::string s = status->get<std::string>();
  if (s != "ok" && s != "failed") return false;
  r.status = s == "ok" ? SampleStatus::ok : SampleStatus::failed;
  r.message = message->get<std::string>();
  if (!read_journal_number(*speed, r.driven_speed)) return false;
  const std::size_t n = shape.n_signals;
  if (indicators->size() != n * shape.n_indicators || (psd && psd->size() != n)) return false;
  // A failed sample may have stopped before its draws were all made.
  if (draws->size() != shape.n_draws && !(r.status == SampleStatus::failed && draws->empty()))
    return false;
  r.indicators.assign(indicators->size(), 0.0);
  for (std::size_t q = 0; q < indicators->size(); ++q)
    if (!read_journal_number((*indicators)[q], r.indicators[q])) return false;
  r.draws.assign(draws->size(), 0.0);
  for (std::size_t q = 0; q < draws->size(); ++q)
    if (!read_journal_number((*draws)[q], r.draws[q])) return false;
  r.psd.assign(n, {});
  if (!psd) return true;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(*psd)[k].is_array()) return false;
    const json& spectrum = (*psd)[k];
    if (!spectrum.empty() && spectrum.size() != shape.n_bins) return false;
    r.psd[k].resize(spectrum.size());
    for (std::size_t b = 0; b < spectrum.size(); ++b)
      if (!read_journal_number(spectrum[b], r.psd[k][b])) return false;
  }
  return true;
}

}  // namespace

void check_plan_file(const std::string& folder, const std::string& plan_json,
                     const std::string& option) {
  const std::filesystem::path dir(folder);
  std::ifstream plan(dir / "plan.json");
  if (!plan) throw InputError(option, folder, "holds no plan.json: nothing to resume");
  std::stringstream text;
  text << plan.rdbuf();
  // Parsed strictly: an empty or garbage plan.json is no plan, not "not unequal" to this one.
  const json found = json::parse(text.str(), nullptr, false);
  if (found.is_discarded() || !found.is_object())
    throw InputError(option, folder, "its plan.json is not a valid plan (empty or damaged)");
  if (found != json::parse(plan_json))
    throw InputError(option, folder,
                     "holds an ensemble of another plan (plan.json differs from these keys)");
}

std::string damaged_records_note(const std::string& path, const JournalReading& reading) {
  if (reading.n_damaged == 0) return "";
  std::string note = path + ": " + std::to_string(reading.n_damaged) +
                     (reading.n_damaged == 1 ? " record fails its" : " records fail their") +
                     " checksum (damaged): line" + (reading.n_damaged == 1 ? " " : "s ");
  for (std::size_t k = 0; k < reading.damaged_lines.size(); ++k)
    note += (k ? ", " : "") + std::to_string(reading.damaged_lines[k]);
  if (reading.n_damaged > reading.damaged_lines.size()) note += ", ...";
  return note;
}

JournalReading for_each_journal_record(
    const std::string& path, const JournalShape& shape, bool repair,
    const std::function<void(SampleResult&, const std::string&, std::uint64_t)>& record) {
  JournalReading reading;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return reading;
  // A directory (or a device, a FIFO) in its place would read as an endless or empty stream.
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(repair ? "--resume" : "journal", path,
                     "is not a regular file: not a journal vbi wrote (move it away, or start anew "
                     "with --overwrite)");
  if (repair) {
    // A last line cut by a kill is cut back, so that the next append starts a line of its own:
    // look back from the end for the last newline.
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in.tellg();
    std::streamoff complete = 0;
    std::vector<char> block(1 << 16);
    for (std::streamoff end = size; end > 0 && complete == 0;) {
      const std::streamoff begin = std::max<std::streamoff>(0, end - static_cast<long>(block.size()));
      in.seekg(begin);
      in.read(block.data(), end - begin);
      for (std::streamoff k = end - begin; k > 0; --k)
        if (block[static_cast<std::size_t>(k - 1)] == '\n') {
          complete = begin + k;
          break;
        }
      end = begin;
    }
    in.close();
    if (complete < size) {
      std::filesystem::resize_file(path, static_cast<std::uintmax_t>(complete), ec);
      if (ec) throw InputError("--resume", path, "cannot repair the journal: " + ec.message());
    }
  }
  std::ifstream lines(path, std::ios::binary);
  std::string line, spectra_file;
  std::uint64_t spectra_row = 0, line_number = 0;
  std::size_t n_unchecked = 0;  // records that would be valid but carry no checksum
  bool any_checksum = false;
  const auto damaged = [&] {
    ++reading.n_damaged;
    if (reading.damaged_lines.size() < 5) reading.damaged_lines.push_back(line_number);
  };
  while (std::getline(lines, line)) {
    if (lines.eof()) break;  // a last line without its newline is not complete
    ++line_number;
    SampleResult r;
    const LineCheck check = check_line(line);
    any_checksum = any_checksum || check != LineCheck::missing;
    if (check == LineCheck::failed) {
      damaged();
      continue;
    }
    if (!parse_journal_line(line, shape, r, spectra_file, spectra_row)) {
      ++reading.n_invalid;
      continue;
    }
    if (check == LineCheck::missing) {
      // Never passed on: in a journal of checked records it is a damaged one, and a journal
      // without any is refused below.
      ++n_unchecked;
      damaged();
      continue;
    }
    ++reading.n_records;
    record(r, spectra_file, spectra_row);
  }
  if (n_unchecked > 0 && !any_checksum)
    throw InputError(repair ? "--resume" : "vbi merge", path,
                     std::string("its records carry no checksum: a journal of a vbi before "
                                 "records were checksummed; ") +
                         (repair ? "finish the study with the vbi that began it, or start it "
                                   "anew with --overwrite"
                                 : "merge it with the vbi that wrote it, or run it again with "
                                   "this one"));
  return reading;
}

std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       const JournalShape& shape) {
  check_plan_file(folder, plan_json, "--resume");
  std::vector<SampleResult> done;
  std::vector<bool> seen(shape.n_samples, false);
  // An invalid or damaged line (tampered, another plan's) or a repeated index is skipped: that
  // sample is simply run again, and the rest of the journal still counts.
  for_each_journal_record(
      (std::filesystem::path(folder) / "journal.jsonl").string(), shape, true,
      [&](SampleResult& r, const std::string&, std::uint64_t) {
        if (seen[r.index]) return;
        seen[r.index] = true;
        done.push_back(std::move(r));
      });
  return done;
}

void append_journal(const std::string& folder, const std::vector<SampleResult>& results) {
  append_journal_file((std::filesystem::path(folder) / "journal.jsonl").string(), results);
}

void append_journal_file(const std::string& path, const std::vector<SampleResult>& results,
                         const std::string& spectra_file, std::uint64_t first_row) {
  std::string text;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const SampleResult& r = results[k];
    if (r.status == SampleStatus::pending) continue;
    json j;
    j["index"] = r.index;
    j["status"] = to_string(r.status);
    j["message"] = r.message;
    j["speed"] = journal_number(r.driven_speed);
    json indicators = json::array(), draws = json::array();
    for (double v : r.indicators) indicators.push_back(journal_number(v));
    for (double v : r.draws) draws.push_back(journal_number(v));
    j["indicators"] = indicators;
    j["draws"] = draws;
    if (spectra_file.empty()) {
      json psd = json::array();
      for (const auto& spectrum_values : r.psd) {
        json spectrum = json::array();
        for (double d : spectrum_values) spectrum.push_back(journal_number(d));
        psd.push_back(spectrum);
      }
      j["psd"] = psd;
    } else {
      j["spectra"] = {spectra_file, first_row + k};
    }
    text += with_checksum(j.dump()) + "\n";
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, "", std::string("cannot append: ") + std::strerror(errno));
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(path, "", std::string("cannot append: ") + std::strerror(error));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // The journal is what --resume trusts: on disk before the next chunk starts.
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!synced)
    throw InputError(path, "", std::string("cannot write to disk: ") + std::strerror(error));
}

}  // namespace vbi
