// Results folders that notice damage: every journal line, spectra chunk and kept history carries
// its own checksum, verified by --resume and vbi merge. A value edited inside a valid journal
// line, a tampered copy placed before the original, overwritten PSD bytes in the HDF5 store and a
// damaged kept history never reach samples.csv or summary.json: --resume runs those samples again
// (to the bytes of the undamaged run), vbi merge skips the record and refuses what it then lacks,
// naming the file and the line or rows. A damaged keys.json is written again by --resume; a
// refused resume leaves no .vbi.lock.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../support/run_vbi.hpp"
#include "vbi/io/hdf5_store.hpp"
#include "vbi/io/history_store.hpp"

namespace {

namespace fs = std::filesystem;
using Result = vbi::test::CommandResult;

Result run(const std::string& args) { return vbi::test::run_vbi(args); }
std::string slurp(const std::string& path) { return vbi::test::read_file(path); }

/// 2 damping levels x 4 replicates on an ISO 8608 road (8 samples).
const std::string plan =
    " --road.profile iso8608 --vehicle.start -20 --ensemble.damping_ratios 0,0.05"
    " --ensemble.signals axle1_acc --ensemble.profiles 4";

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const std::string& line : lines) out << line << "\n";
}

/// `line` with one digit of its first indicator changed: valid JSON of the plan's shape.
std::string with_edited_value(std::string line) {
  const std::size_t at = line.find("\"indicators\":[") + 15;
  REQUIRE(at > 15);
  line[at] = line[at] == '9' ? '8' : static_cast<char>(line[at] + 1);
  return line;
}

/// Overwrites the stored bytes of row `row`'s first value of the spectra file's first signal
/// (stored plain, the default) with those of 1.0.
void overwrite_psd_value(const std::string& path, std::uint64_t row, const std::string& signal,
                         std::size_t n_bins) {
  double value = 0.0;
  {
    vbi::SpectraReader reader(path, {signal}, n_bins);
    value = reader.row(row, 0)[1];
  }
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string pattern(reinterpret_cast<const char*>(&value), sizeof value);
  const std::size_t at = bytes.find(pattern);
  REQUIRE(at != std::string::npos);
  const double one = 1.0;
  std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
  out.seekp(static_cast<std::streamoff>(at));
  out.write(reinterpret_cast<const char*>(&one), sizeof one);
}

/// The PSD bins of the plan: spectra.csv's rows of its first group, condition and signal.
std::size_t n_bins_of(const std::string& folder) {
  const std::vector<std::string> lines = lines_of(folder + "/spectra.csv");
  REQUIRE(lines.size() > 1);
  std::size_t end = 0;
  for (int field = 0; field < 3; ++field) end = lines[1].find(',', end) + 1;
  const std::string first = lines[1].substr(0, end);
  std::size_t n = 0;
  while (n + 1 < lines.size() && lines[n + 1].rfind(first, 0) == 0) ++n;
  return n;
}

/// Overwrites the stored bytes of one value of the first history of the folder's first history
/// file (stored plain) with those of another number.
void overwrite_history_value(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder + "/histories")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE_FALSE(files.empty());
  const std::string path = files.front().string();
  const std::size_t index = vbi::history_file_indices(path).front();
  const double value = vbi::read_history_file(path, index)(100, 1), other = value + 1.0;
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string pattern(reinterpret_cast<const char*>(&value), sizeof value);
  const std::size_t at = bytes.find(pattern);
  REQUIRE(at != std::string::npos);
  std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
  out.seekp(static_cast<std::streamoff>(at));
  out.write(reinterpret_cast<const char*>(&other), sizeof other);
}

}  // namespace

TEST_CASE("damaged folders: --resume runs damaged records again, to the undamaged bytes",
          "[app][study][folders]") {
  std::system("rm -rf dmg_ref dmg");
  REQUIRE(run("study" + plan + " --out dmg_ref").status == 0);
  const std::vector<std::string> journal = lines_of("dmg_ref/journal.jsonl");
  REQUIRE(journal.size() == 8);
  const auto fresh_copy = [] {
    std::system("rm -rf dmg && cp -r dmg_ref dmg && rm dmg/samples.csv dmg/summary.json "
                "dmg/spectra.csv");
  };
  const auto check_same = [] {
    CHECK(slurp("dmg/samples.csv") == slurp("dmg_ref/samples.csv"));
    CHECK(slurp("dmg/summary.json") == slurp("dmg_ref/summary.json"));
    CHECK(slurp("dmg/spectra.csv") == slurp("dmg_ref/spectra.csv"));
  };
  SECTION("a value edited inside a valid journal line") {
    fresh_copy();
    std::vector<std::string> lines = journal;
    lines[2] = with_edited_value(lines[2]);
    write_lines("dmg/journal.jsonl", lines);
    const Result r = run("study" + plan + " --resume --out dmg");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("dmg/journal.jsonl: 1 record fails its checksum (damaged): "
                                      "line 3") &&
                          Catch::Contains("1 of 8 samples to run (resumed)"));
    check_same();
  }
  SECTION("a tampered copy placed before the original") {
    fresh_copy();
    std::vector<std::string> lines = journal;
    lines.insert(lines.begin(), with_edited_value(journal[5]));
    write_lines("dmg/journal.jsonl", lines);
    const Result r = run("study" + plan + " --resume --out dmg");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("1 record fails its checksum (damaged): line 1"));
    CHECK_THAT(r.out, !Catch::Contains("samples to run"));  // the original counts
    check_same();
  }
  SECTION("overwritten PSD bytes in the HDF5 store") {
    fresh_copy();
    overwrite_psd_value("dmg/spectra/main.1.h5", 5, "axle1_acc", n_bins_of("dmg_ref"));
    const Result r = run("study" + plan + " --resume --out dmg");
    INFO(r.out);
    CHECK(r.status == 0);
    // The run's chunk of rows is one checksummed chunk: its samples run again.
    CHECK_THAT(r.out, Catch::Contains("dmg/spectra/main.1.h5: rows 0-7 fail their checksum "
                                      "(damaged)") &&
                          Catch::Contains("8 of 8 samples to run (resumed)"));
    check_same();
  }
  std::system("rm -rf dmg_ref dmg");
}

TEST_CASE("damaged folders: vbi merge skips a damaged record, refuses what it then lacks",
          "[app][study][folders]") {
  std::system("rm -rf mdmg_all mdmg_p1 mdmg_p2 mdmg_out");
  REQUIRE(run("study" + plan + " --out mdmg_all").status == 0);
  REQUIRE(run("study" + plan + " --part 1/2 --out mdmg_p1").status == 0);
  REQUIRE(run("study" + plan + " --part 2/2 --out mdmg_p2").status == 0);
  const std::vector<std::string> journal = lines_of("mdmg_p1/journal.jsonl");
  // A tampered copy before the original: skipped with a note, the merge is the unsplit run's.
  std::vector<std::string> lines = journal;
  lines.insert(lines.begin(), with_edited_value(journal[1]));
  write_lines("mdmg_p1/journal.jsonl", lines);
  Result r = run("merge --out mdmg_out mdmg_p1 mdmg_p2");
  INFO(r.out);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("vbi merge: mdmg_p1/journal.jsonl: 1 record fails its "
                                    "checksum (damaged): line 1"));
  CHECK(slurp("mdmg_out/samples.csv") == slurp("mdmg_all/samples.csv"));
  CHECK(slurp("mdmg_out/summary.json") == slurp("mdmg_all/summary.json"));
  // An edited value with no intact copy: no outputs, the line named, the sample listed.
  lines = journal;
  lines[1] = with_edited_value(lines[1]);
  write_lines("mdmg_p1/journal.jsonl", lines);
  r = run("merge --overwrite --out mdmg_out mdmg_p1 mdmg_p2");
  INFO(r.out);
  CHECK(r.status == 3);
  CHECK_THAT(r.out, Catch::Contains("mdmg_p1/journal.jsonl: 1 record fails its checksum "
                                    "(damaged): line 2") &&
                        Catch::Contains("1 of 8 samples are in none of the folders intact"));
  CHECK_FALSE(fs::exists("mdmg_out/samples.csv"));
  CHECK_FALSE(fs::exists("mdmg_out/summary.json"));
  // Overwritten PSD bytes: the rows named, their samples not merged.
  write_lines("mdmg_p1/journal.jsonl", journal);
  overwrite_psd_value("mdmg_p2/spectra/main.1.h5", 1, "axle1_acc", n_bins_of("mdmg_all"));
  r = run("merge --overwrite --out mdmg_out mdmg_p1 mdmg_p2");
  INFO(r.out);
  CHECK(r.status == 3);
  CHECK_THAT(r.out, Catch::Contains("mdmg_p2/spectra/main.1.h5: rows 0-3 fail their checksum "
                                    "(damaged)") &&
                        Catch::Contains("4 of 8 samples are in none of the folders intact"));
  CHECK_FALSE(fs::exists("mdmg_out/samples.csv"));
  // --resume of the part runs them again; then the merge is the unsplit run's.
  REQUIRE(run("study" + plan + " --part 2/2 --resume --out mdmg_p2").status == 0);
  r = run("merge --overwrite --out mdmg_out mdmg_p1 mdmg_p2");
  CHECK(r.status == 0);
  CHECK(slurp("mdmg_out/samples.csv") == slurp("mdmg_all/samples.csv"));
  CHECK(slurp("mdmg_out/spectra.csv") == slurp("mdmg_all/spectra.csv"));
  std::system("rm -rf mdmg_all mdmg_p1 mdmg_p2 mdmg_out");
}

TEST_CASE("damaged folders: a kept history that fails its checksum runs again, merge refuses it",
          "[app][study][folders]") {
  std::system("rm -rf hdmg hdmg_p1 hdmg_p2 hdmg_out");
  const std::string kept = plan + " --ensemble.keep_histories true --ensemble.history_compression 0";
  REQUIRE(run("study" + kept + " --out hdmg").status == 0);
  const std::string reference = slurp("hdmg/samples.csv");
  overwrite_history_value("hdmg");
  std::system("rm hdmg/samples.csv");
  Result r = run("study" + kept + " --resume --out hdmg");
  INFO(r.out);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("hdmg/histories: the kept history of 1 finished sample is "
                                    "damaged or missing") &&
                        Catch::Contains("fails its checksum (damaged)") &&
                        Catch::Contains("1 of 8 samples to run (resumed)"));
  CHECK(slurp("hdmg/samples.csv") == reference);
  // The parts of a merge: refused before --out is made, naming the file and the sample.
  REQUIRE(run("study" + kept + " --part 1/2 --out hdmg_p1").status == 0);
  REQUIRE(run("study" + kept + " --part 2/2 --out hdmg_p2").status == 0);
  overwrite_history_value("hdmg_p2");
  r = run("merge --out hdmg_out hdmg_p1 hdmg_p2");
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK_THAT(r.out, Catch::StartsWith("vbi: error: vbi merge = 'sample ") &&
                        Catch::Contains("hdmg_p2/histories/main.1.1.h5") &&
                        Catch::Contains("fails its checksum (damaged)") &&
                        Catch::Contains("vbi study --resume"));
  CHECK_FALSE(fs::exists("hdmg_out"));
  std::system("rm -rf hdmg hdmg_p1 hdmg_p2 hdmg_out");
}

TEST_CASE("damaged folders: --resume writes a damaged keys.json again from its keys",
          "[app][study][folders]") {
  std::system("rm -rf kdmg_p1 kdmg_p2 kdmg_out kdmg_all");
  REQUIRE(run("study" + plan + " --out kdmg_all").status == 0);
  REQUIRE(run("study" + plan + " --part 1/2 --out kdmg_p1").status == 0);
  REQUIRE(run("study" + plan + " --part 2/2 --out kdmg_p2").status == 0);
  const std::string keys = slurp("kdmg_p1/keys.json");
  for (const std::string& damaged :
       {std::string("garbage\n"), std::string(""), keys.substr(0, keys.size() / 2)}) {
    std::ofstream("kdmg_p1/keys.json") << damaged;
    const Result r = run("study" + plan + " --part 1/2 --resume --out kdmg_p1");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("kdmg_p1/keys.json did not give the folder's plan (missing "
                                      "or damaged): written again from these keys"));
    CHECK(slurp("kdmg_p1/keys.json") == keys);
  }
  // Edited to another plan: also written again (merge rebuilds the plan from it).
  std::string other = keys;
  other.replace(other.find("0,0.05"), 6, "0,0.07");
  std::ofstream("kdmg_p1/keys.json") << other;
  REQUIRE(run("study" + plan + " --part 1/2 --resume --out kdmg_p1").status == 0);
  CHECK(slurp("kdmg_p1/keys.json") == keys);
  // An intact one is kept as it is, without a note.
  const Result again = run("study" + plan + " --part 1/2 --resume --out kdmg_p1");
  CHECK_THAT(again.out, !Catch::Contains("keys.json"));
  REQUIRE(run("merge --out kdmg_out kdmg_p1 kdmg_p2").status == 0);
  CHECK(slurp("kdmg_out/samples.csv") == slurp("kdmg_all/samples.csv"));
  std::system("rm -rf kdmg_p1 kdmg_p2 kdmg_out kdmg_all");
}

TEST_CASE("damaged folders: a refused resume leaves no .vbi.lock, a journal without checksums is "
          "refused",
          "[app][study][folders]") {
  std::system("rm -rf ldmg");
  REQUIRE(run("study" + plan + " --out ldmg").status == 0);
  fs::remove("ldmg/.vbi.lock");
  // A journal that is a directory: refused after the lock is taken.
  fs::rename("ldmg/journal.jsonl", "ldmg/journal.kept");
  fs::create_directory("ldmg/journal.jsonl");
  Result r = run("study" + plan + " --resume --out ldmg");
  CHECK(r.status == 2);
  CHECK_THAT(r.out, Catch::Contains("is not a regular file"));
  CHECK_FALSE(fs::exists("ldmg/.vbi.lock"));
  // A journal of a vbi before the checksums: refused in one line naming the file.
  fs::remove("ldmg/journal.jsonl");
  std::vector<std::string> lines = lines_of("ldmg/journal.kept");
  for (std::string& line : lines) line = line.substr(0, line.rfind(",\"crc32\"")) + "}";
  write_lines("ldmg/journal.jsonl", lines);
  std::ofstream("ldmg/keys.json") << "garbage\n";
  r = run("study" + plan + " --resume --out ldmg");
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  CHECK_THAT(r.out, Catch::StartsWith("vbi: error: --resume = 'ldmg/journal.jsonl': its records "
                                      "carry no checksum"));
  CHECK_FALSE(fs::exists("ldmg/.vbi.lock"));
  CHECK(slurp("ldmg/keys.json") == "garbage\n");  // a refused resume writes nothing
  // A lock file that was there before a refusal stays.
  std::ofstream("ldmg/.vbi.lock").flush();
  r = run("study" + plan + " --resume --out ldmg");
  CHECK(r.status == 2);
  CHECK(fs::exists("ldmg/.vbi.lock"));
  std::system("rm -rf ldmg");
}
