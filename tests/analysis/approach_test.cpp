// The approach (analysis/approach.hpp): crossings handed one approach driven for them all get the
// bits of crossings that drive their own, and a crossing refuses an approach that does not fit it.
#include "vbi/analysis/approach.hpp"

#include <catch2/catch.hpp>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/road/road_spec.hpp"

using namespace vbi;

namespace {

/// The seed half car on an ISO 8608 road from x = -40 m: a 2 s approach at 20 m/s.
Scenario approach_scenario() {
  Scenario s;
  s.road.source = Iso8608RoadSource{};
  s.motion.start = -40.0;
  return s;
}

/// Every value of both tables the same bits (NaN equal to NaN).
bool same_history(const HistoryTable& a, const HistoryTable& b) {
  if (a.columns() != b.columns() || a.n_rows() != b.n_rows()) return false;
  for (std::size_t i = 0; i < a.n_rows(); ++i)
    for (std::size_t j = 0; j < a.n_columns(); ++j)
      if (!(a(i, j) == b(i, j) || (a(i, j) != a(i, j) && b(i, j) != b(i, j)))) return false;
  return true;
}

/// Counts the states replayed and keeps the first time.
struct Counting final : Observer {
  long n = 0;
  double first_t = -1.0;
  void observe(const State& s) override {
    if (n++ == 0) first_t = s.t;
  }
};

}  // namespace

TEST_CASE("approach: crossings of other bridges handed one approach give their own bits",
          "[approach]") {
  Scenario s = approach_scenario();
  const auto [x0, x1] = wheel_path(s, crossing_end_time(s));
  const auto road = make_road_profile(s.road, x0 - 10.0, x1 + 10.0);
  // Every row (record_from 0) and the rows from 0.1 s before the entry: both observe the
  // approach, the second only its end.
  for (const double record_from : {0.0, 1.9}) {
    INFO("record_from " << record_from);
    const Approach approach = drive_approach(s, *road, record_from);
    CHECK(approach.n_steps() > 1900);
    // Other damping and a damaged deck (whose growth bounds differ): the same vehicles.
    for (const double zeta : {0.0, 0.03, 0.05}) {
      for (const double damaged : {1.0, 0.5}) {
        Scenario level = s;
        level.damping.damping_ratio = zeta;
        if (damaged < 1.0) level.beam.damage = {{6.0, 9.0, damaged}};
        const Bridge bridge(level.beam, level.damping);
        const CrossingResult own = simulate_crossing(bridge, level, *road, record_from);
        const CrossingResult handed =
            simulate_crossing(bridge, level, *road, record_from, nullptr, &approach);
        CHECK(handed.n_approach_steps == own.n_approach_steps);
        CHECK(own.n_approach_steps == approach.n_steps());
        CHECK(same_history(handed.history, own.history));
      }
    }
  }
}

TEST_CASE("approach: the states kept are those from keep_from on", "[approach]") {
  const Scenario s = approach_scenario();
  const auto [x0, x1] = wheel_path(s, crossing_end_time(s));
  const auto road = make_road_profile(s.road, x0 - 10.0, x1 + 10.0);
  const Approach every = drive_approach(s, *road, 0.0);
  Counting all;
  every.replay(all);
  CHECK(every.kept_from() < 0.0);
  CHECK(all.n == every.n_steps() + 1);  // the start, then every step
  CHECK(all.first_t == 0.0);
  const Approach end = drive_approach(s, *road, 1.9);
  Counting last;
  end.replay(last);
  CHECK(end.kept_from() == Approx(1.8995));
  CHECK(last.first_t == Approx(1.9));
  CHECK(last.n == end.n_steps() - 1899);
  // Both ended in the same state.
  CHECK(end.end().step == every.end().step);
  CHECK((end.end().u.array() == every.end().u.array()).all());
  CHECK((end.end().a.array() == every.end().a.array()).all());
}

TEST_CASE("approach: a crossing refuses an approach that does not fit it", "[approach]") {
  const Scenario s = approach_scenario();
  const auto [x0, x1] = wheel_path(s, crossing_end_time(s));
  const auto road = make_road_profile(s.road, x0 - 20.0, x1 + 20.0);
  const Bridge bridge(s.beam, s.damping);
  const Approach approach = drive_approach(s, *road, 1.9);
  // Fewer steps (a later start), fewer DOFs (the quarter car), rows wanted before the states kept.
  Scenario later = s;
  later.motion.start = -39.0;
  Scenario quarter = s;
  quarter.load = find_vehicle_preset("quarter_car")->spec;
  CHECK_THROWS_AS(simulate_crossing(bridge, later, *road, 1.9, nullptr, &approach),
                  PreconditionError);
  CHECK_THROWS_AS(simulate_crossing(bridge, quarter, *road, 1.9, nullptr, &approach),
                  PreconditionError);
  CHECK_THROWS_AS(simulate_crossing(bridge, s, *road, 0.0, nullptr, &approach), PreconditionError);
  CHECK_NOTHROW(simulate_crossing(bridge, s, *road, 1.9, nullptr, &approach));
  // A moving force has no approach to drive.
  Scenario force = s;
  force.load = MovingForceLoad{};
  force.motion.start = 0.0;
  CHECK_THROWS_AS(drive_approach(force, *road, 0.0), PreconditionError);
}
