// The journal's records carry their own check (io/journal): a line whose bytes were edited (a
// value, a spectra row), a tampered copy placed before the original, a line whose checksum was
// removed are never read as results; a journal none of whose lines has a checksum (one of a vbi
// before them) is refused naming the file.
#include "vbi/io/journal.hpp"

#include <zlib.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/core/error.hpp"

namespace fs = std::filesystem;

namespace {

const vbi::JournalShape shape{8, 2, 2, 1, 3};

vbi::SampleResult sample(std::size_t index, double scale) {
  vbi::SampleResult r;
  r.index = index;
  r.status = vbi::SampleStatus::ok;
  r.driven_speed = 20.0 + scale;
  r.indicators = {scale, 2 * scale, 3 * scale, 4 * scale};
  r.draws = {16200.0 * scale};
  r.psd = {{1.0 * scale, 2.0, 3.0}, {}};
  return r;
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const std::string& line : lines) out << line << "\n";
}

/// The records of `path` as (index, first indicator).
std::vector<std::pair<std::size_t, double>> records(const fs::path& path,
                                                     vbi::JournalReading* reading = nullptr) {
  std::vector<std::pair<std::size_t, double>> found;
  const vbi::JournalReading r = vbi::for_each_journal_record(
      path.string(), shape, false, [&](vbi::SampleResult& s, const std::string&, std::uint64_t) {
        found.emplace_back(s.index, s.indicators.front());
      });
  if (reading) *reading = r;
  return found;
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / "vbi_journal_checksum_test";
  fs::path journal = dir / "journal.jsonl";
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    vbi::append_journal_file(journal.string(), {sample(0, 1.5), sample(1, 2.5), sample(2, 3.5)});
  }
  ~Scratch() { fs::remove_all(dir); }
};

}  // namespace

TEST_CASE("journal: every line ends in its checksum, the CRC-32 of the bytes before it", "[io]") {
  const Scratch s;
  const std::vector<std::string> lines = lines_of(s.journal);
  REQUIRE(lines.size() == 3);
  for (const std::string& line : lines) {
    const std::size_t at = line.rfind(",\"crc32\":\"");
    REQUIRE(at != std::string::npos);
    REQUIRE(line.size() == at + 20);
    const auto crc = crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(line.data()), at);
    char hex[9];
    std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
    CHECK(line.substr(at + 10, 8) == hex);
  }
  vbi::JournalReading reading;
  CHECK(records(s.journal, &reading) ==
        std::vector<std::pair<std::size_t, double>>{{0, 1.5}, {1, 2.5}, {2, 3.5}});
  CHECK(reading.n_records == 3);
  CHECK(reading.n_damaged == 0);
  CHECK(vbi::damaged_records_note(s.journal.string(), reading).empty());
}

TEST_CASE("journal: an edited value inside a valid line is a damaged record, not a result",
          "[io]") {
  const Scratch s;
  std::vector<std::string> lines = lines_of(s.journal);
  // One digit of an indicator: still valid JSON of the plan's shape, another number.
  const std::size_t at = lines[1].find("2.5");
  REQUIRE(at != std::string::npos);
  lines[1].replace(at, 3, "2.6");
  write_lines(s.journal, lines);
  vbi::JournalReading reading;
  CHECK(records(s.journal, &reading) ==
        std::vector<std::pair<std::size_t, double>>{{0, 1.5}, {2, 3.5}});
  CHECK(reading.n_damaged == 1);
  CHECK(reading.damaged_lines == std::vector<std::uint64_t>{2});
  CHECK(vbi::damaged_records_note(s.journal.string(), reading) ==
        s.journal.string() + ": 1 record fails its checksum (damaged): line 2");
  // So is an edited spectra row, an edited checksum, and a line whose checksum was removed.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"\"index\":0", "\"index\":4"}, {"\"crc32\":\"", "\"crc32\":\"0"}}) {
    std::vector<std::string> edited = lines_of(s.journal);
    const std::size_t where = edited[0].find(from);
    REQUIRE(where != std::string::npos);
    edited[0].replace(where, from.size(), to);
    write_lines(s.journal, edited);
    CHECK(records(s.journal, &reading) == std::vector<std::pair<std::size_t, double>>{{2, 3.5}});
    CHECK(reading.n_damaged == 2);
    write_lines(s.journal, lines);
  }
  std::vector<std::string> unchecked = lines;
  unchecked[0] = unchecked[0].substr(0, unchecked[0].rfind(",\"crc32\"")) + "}";
  write_lines(s.journal, unchecked);
  CHECK(records(s.journal, &reading) == std::vector<std::pair<std::size_t, double>>{{2, 3.5}});
  CHECK(reading.n_damaged == 2);
  CHECK(reading.damaged_lines == std::vector<std::uint64_t>{1, 2});
}

TEST_CASE("journal: a tampered copy placed before the original is skipped, the original read",
          "[io]") {
  const Scratch s;
  const std::vector<std::string> lines = lines_of(s.journal);
  std::string tampered = lines[2];
  tampered.replace(tampered.find("3.5"), 3, "9.5");
  write_lines(s.journal, {tampered, lines[0], lines[1], lines[2]});
  const fs::path plan = s.dir / "plan.json";
  std::ofstream(plan) << "{}\n";
  const std::vector<vbi::SampleResult> done = vbi::read_journal(s.dir.string(), "{}\n", shape);
  REQUIRE(done.size() == 3);
  CHECK(done[0].index == 0);
  CHECK(done[2].index == 2);
  CHECK(done[2].indicators.front() == 3.5);
}

TEST_CASE("journal: one without any checksum (a vbi before them) is refused naming the file",
          "[io]") {
  const Scratch s;
  std::vector<std::string> lines = lines_of(s.journal);
  for (std::string& line : lines) line = line.substr(0, line.rfind(",\"crc32\"")) + "}";
  write_lines(s.journal, lines);
  const auto ignore = [](vbi::SampleResult&, const std::string&, std::uint64_t) {};
  const std::string message = vbi::test::input_error_message(
      [&] { vbi::for_each_journal_record(s.journal.string(), shape, true, ignore); });
  CHECK_THAT(message, Catch::Contains("--resume") && Catch::Contains(s.journal.string()) &&
                          Catch::Contains("its records carry no checksum") &&
                          Catch::Contains("--overwrite"));
  CHECK_THAT(vbi::test::input_error_message(
                 [&] { vbi::for_each_journal_record(s.journal.string(), shape, false, ignore); }),
             Catch::Contains("vbi merge") && Catch::Contains("carry no checksum"));
  // Garbage without checksums is no journal of records at all: nothing to refuse, nothing read.
  write_lines(s.journal, {"{}", "garbage"});
  vbi::JournalReading reading;
  CHECK(records(s.journal, &reading).empty());
  CHECK(reading.n_invalid == 2);
  CHECK(reading.n_damaged == 0);
}
