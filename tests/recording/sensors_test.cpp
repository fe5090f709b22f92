// Deck sensors anywhere, the response under the wheels and the static response
// (recording/probe.hpp, recording/deck_response.hpp; docs/theory.md §2.6).
#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/load_effects.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

namespace {
Scenario moving_force_with_sensors() {
  Scenario s;
  s.load = MovingForceLoad{1e5};
  s.motion = {20.0, 0.0};
  s.sensors.sensors = {{"mid", 7.5}, {"off_node", 4.1}};
  s.sensors.under_wheels = true;
  s.sensors.static_response = true;
  return s;
}
}  // namespace

TEST_CASE("sensor columns: names, units, and the same values as the fixed midspan probe",
          "[recording][sensors]") {
  const CrossingResult r = simulate_crossing(moving_force_with_sensors());
  for (const char* name :
       {"mid_disp", "mid_vel", "mid_acc", "mid_rot", "mid_curv", "mid_moment", "mid_shear",
        "mid_disp_static", "mid_moment_static", "off_node_shear", "deck_under1_disp",
        "deck_under1_moment", "deck_under1_disp_static", "deck_under1_moment_static"})
    CHECK(r.history.has_column(name));
  CHECK_FALSE(r.history.has_column("mid_acc_static"));  // no static part of an acceleration
  CHECK(r.history.column("mid_disp") == r.history.column("bridge_mid_disp"));
  CHECK(r.history.column("mid_acc") == r.history.column("bridge_mid_acc"));
  for (const Probe& p : r.probes)
    if (p.name == "mid_moment") CHECK(p.unit == "N m");
}

TEST_CASE("static deflection under the load is the exact influence line at nodes",
          "[recording][sensors]") {
  // Simply supported: w(a; a) = −P a² (L − a)² / (3 EJ L) under the load (downward), exact at the
  // nodes of the Hermite mesh.
  const CrossingResult r = simulate_crossing(moving_force_with_sensors());
  const auto x = r.history.column("x_front");
  const auto w = r.history.column("deck_under1_disp_static");
  const double l = 15, ej = 3.5e10 * 0.5273, p = 1e5;
  int checked = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double node = std::round(x[i] / 0.75) * 0.75;
    if (std::abs(x[i] - node) > 1e-9 || x[i] > l) continue;
    const double exact = -p * x[i] * x[i] * (l - x[i]) * (l - x[i]) / (3 * ej * l);
    CHECK(w[i] == Approx(exact).margin(1e-12));
    ++checked;
  }
  CHECK(checked >= 5);  // rows whose load position is a node to round-off
}

TEST_CASE("extremes: time and position of each column's max and min, and the DAF",
          "[recording][sensors]") {
  const CrossingResult r = simulate_crossing(moving_force_with_sensors());
  const std::vector<ColumnExtremes> e = column_extremes(r.history, r.probes);
  const auto find = [&](const std::string& name) {
    for (const ColumnExtremes& c : e)
      if (c.column == name) return c;
    FAIL("no column " << name);
    return ColumnExtremes{};
  };
  const ColumnExtremes moment = find("mid_moment_static");
  // The static midspan moment peaks with the load at midspan: P L / 4.
  CHECK(moment.max == Approx(1e5 * 15 / 4).epsilon(1e-9));
  CHECK(moment.x_front_at_max_m == Approx(7.5).margin(1e-9));
  CHECK(moment.t_at_max_s == Approx(7.5 / 20).margin(1e-9));
  const ColumnExtremes dynamic = find("mid_disp");
  const ColumnExtremes quasi_static = find("mid_disp_static");
  CHECK(dynamic.dynamic_amplification ==
        Approx(std::max(std::abs(dynamic.max), std::abs(dynamic.min)) /
               std::max(std::abs(quasi_static.max), std::abs(quasi_static.min))));
  CHECK(std::isnan(find("mid_acc").dynamic_amplification));
  CHECK(extremes_csv(e).rfind("column,unit,max,t_at_max_s", 0) == 0);
}

TEST_CASE("recorded columns: only those asked for (and t), each with the values of a full run",
          "[recording][sensors]") {
  // A study that keeps no histories records just its signals' columns (recording/sensor_layout).
  Scenario s;  // the seed quarter car
  s.sensors.sensors = {{"mid", 7.5}};
  const CrossingResult full = simulate_crossing(s);
  s.sensors.recorded = {"mid_moment", "axle1_acc", "contact1_force"};
  const CrossingResult part = simulate_crossing(s);
  REQUIRE(part.history.n_columns() == 4);
  CHECK(part.history.column_index("t") == 0);
  for (const char* name : {"t", "mid_moment", "axle1_acc", "contact1_force"})
    CHECK(part.history.column(name) == full.history.column(name));
  CHECK_FALSE(part.history.has_column("bridge_mid_disp"));

  s.sensors.recorded = {"no_such_column"};
  CHECK_THROWS_AS(simulate_crossing(s), PreconditionError);
}
