// The ensemble journal round-trips every value, NaN and infinities included (they used to be
// written as null and then fail to read back).
#include "vbi/io/ensemble_output.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "vbi/io/files.hpp"

namespace fs = std::filesystem;

TEST_CASE("journal: non-finite values read back as they were written", "[io]") {
  const fs::path dir = fs::temp_directory_path() / "vbi_journal_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string plan = "{\"ensemble.profiles\": \"2\"}\n";
  vbi::write_file_atomically((dir / "plan.json").string(), plan);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  vbi::SampleResult r;
  r.index = 1;
  r.status = vbi::SampleStatus::failed;
  r.message = "a \"quoted\" reason, with a comma";
  r.driven_speed = 19.5;
  r.indicators = {nan, 0.25, inf, 0.5};  // 2 signals x 2 indicators
  r.draws = {16000.5};
  r.psd = {{}, {1.0, -inf, nan}};
  vbi::append_journal(dir.string(), {r});
  const auto back = vbi::read_journal(dir.string(), plan, vbi::JournalShape{2, 2, 2, 1, 3});
  REQUIRE(back.size() == 1);
  const vbi::SampleResult& b = back.front();
  CHECK(b.index == 1);
  CHECK(b.status == vbi::SampleStatus::failed);
  CHECK(b.message == r.message);
  CHECK(b.driven_speed == 19.5);
  REQUIRE(b.indicators.size() == 4);
  CHECK(std::isnan(b.indicators[0]));
  CHECK(b.indicators[1] == 0.25);
  CHECK(b.indicators[2] == inf);
  CHECK(b.draws == std::vector<double>{16000.5});
  CHECK(b.psd[0].empty());
  REQUIRE(b.psd[1].size() == 3);
  CHECK(b.psd[1][1] == -inf);
  CHECK(std::isnan(b.psd[1][2]));
  // The same record under a plan of other sizes is not this plan's: skipped.
  CHECK(vbi::read_journal(dir.string(), plan, vbi::JournalShape{2, 3, 2, 1, 3}).empty());
  CHECK(vbi::read_journal(dir.string(), plan, vbi::JournalShape{2, 2, 3, 1, 3}).empty());
  CHECK(vbi::read_journal(dir.string(), plan, vbi::JournalShape{2, 2, 2, 2, 3}).empty());
  CHECK(vbi::read_journal(dir.string(), plan, vbi::JournalShape{1, 2, 2, 1, 3}).empty());
  fs::remove_all(dir);
}
