// The traffic examples (examples/meeting_trucks.ini, examples/convoy.ini) run as the user guide shows
// them, and do what their comments say.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_vbi.hpp"

using vbi::test::read_file;
using vbi::test::run_vbi;

namespace {

/// The history.csv of `folder` as named columns (the whole file; the examples are short).
struct Columns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t index(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    FAIL("no column " << name);
    return 0;
  }
};

Columns read_history(const std::string& folder) {
  std::istringstream in(read_file(folder + "/history.csv"));
  Columns c;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  while (std::getline(header, cell, ',')) c.names.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::stod(cell));
    c.rows.push_back(values);
  }
  return c;
}

}  // namespace

TEST_CASE("example meeting_trucks: the trucks pass each other on the deck", "[app][traffic]") {
  const std::string out = "examples_test_meeting";
  const auto r = run_vbi("run --config " + std::string(VBI_SOURCE_DIR) +
                         "/examples/meeting_trucks.ini --out " + out);
  INFO(r.out);
  REQUIRE(r.status == 0);
  const Columns h = read_history(out);
  const std::size_t t = h.index("t"), x1 = h.index("x_front"), x2 = h.index("v2_x_front");
  const std::size_t p1 = h.index("contact1_force"), p2 = h.index("v2_contact1_force");
  h.index("mid_moment_static");
  // At t = 1.025 s both front axles are at midspan, both on the deck carrying their loads.
  bool met = false;
  for (const auto& row : h.rows)
    if (std::abs(row[t] - 1.025) < 1e-9) {
      met = true;
      CHECK(row[x1] == Approx(10.5));
      CHECK(row[x2] == Approx(10.5));
      CHECK(row[p1] > 1e4);
      CHECK(row[p2] > 1e4);
    }
  CHECK(met);
  // The end: truck 2's last axle (5.3 m behind its front, at larger x) leaves at x = 0.
  CHECK(h.rows.back()[x2] <= -5.3 + 1e-9);
  CHECK_THAT(read_file(out + "/run.json"), Catch::Contains("\"traffic\""));
}

TEST_CASE("example convoy: three half cars a headway apart, the end when the last leaves",
          "[app][traffic]") {
  const std::string out = "examples_test_convoy";
  const auto r =
      run_vbi("run --config " + std::string(VBI_SOURCE_DIR) + "/examples/convoy.ini --out " + out);
  INFO(r.out);
  REQUIRE(r.status == 0);
  const Columns h = read_history(out);
  const std::size_t t = h.index("t"), x1 = h.index("x_front"), x2 = h.index("v2_x_front"),
                    x3 = h.index("v3_x_front");
  h.index("v3_axle2_acc");
  for (std::size_t i = 0; i < h.rows.size(); i += 50) {
    CHECK(h.rows[i][x1] - h.rows[i][x2] == Approx(25.0));
    CHECK(h.rows[i][x2] - h.rows[i][x3] == Approx(25.0));
  }
  CHECK(h.rows.back()[t] == Approx(3.775).margin(1e-3));
}
