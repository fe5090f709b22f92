// The approach memo (coupling/approach_memo.hpp): a crossing that repeats an earlier approach over
// the same road gets the same bits as one that computes it, and anything that changes the approach
// computes it again.
#include "vbi/coupling/approach_memo.hpp"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/road/road_spec.hpp"
#include "vbi/time/integrator_registry.hpp"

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

}  // namespace

TEST_CASE("approach memo: another damping level replays the approach, the same bits",
          "[approach]") {
  Scenario s = approach_scenario();
  const double end = crossing_end_time(s);
  const auto [x0, x1] = wheel_path(s, end);
  const auto road = make_road_profile(s.road, x0 - 10.0, x1 + 10.0);
  // Every row (record_from 0) and the rows from 0.1 s before the entry: both observe the
  // approach, the second only its end.
  for (const double record_from : {0.0, 1.9}) {
    INFO("record_from " << record_from);
    ApproachMemo memo(*road);
    for (const double zeta : {0.0, 0.03, 0.05}) {
      s.damping.damping_ratio = zeta;
      const Bridge bridge(s.beam, s.damping);
      const CrossingResult direct = simulate_crossing(bridge, s, *road, record_from);
      const CrossingResult remembered =
          simulate_crossing(bridge, s, *road, record_from, nullptr, &memo);
      CHECK(remembered.n_approach_steps == direct.n_approach_steps);
      CHECK(direct.n_approach_steps > 1900);
      CHECK(same_history(remembered.history, direct.history));
    }
    CHECK(memo.n_computed() == 1);
    CHECK(memo.n_replayed() == 2);

    // Another speed, another start or another vehicle mass is another approach. 20.001 m/s
    // takes as many approach steps from the same start state: only the motion tells it apart.
    s.damping.damping_ratio = 0.03;
    const Bridge bridge(s.beam, s.damping);
    Scenario faster = s;
    faster.motion.speed = 20.001;
    Scenario later = s;
    later.motion.start = -39.0;
    Scenario heavier = s;
    std::get<VehicleSpec>(heavier.load).body_mass *= 1.01;
    for (const Scenario* other : {&faster, &later, &heavier}) {
      const CrossingResult direct = simulate_crossing(bridge, *other, *road, record_from);
      const CrossingResult remembered =
          simulate_crossing(bridge, *other, *road, record_from, nullptr, &memo);
      CHECK(same_history(remembered.history, direct.history));
    }
    CHECK(simulate_crossing(bridge, faster, *road).n_approach_steps ==
          simulate_crossing(bridge, s, *road).n_approach_steps);
    CHECK(memo.n_computed() == 4);
    CHECK(memo.n_replayed() == 2);
  }
}

TEST_CASE("approach memo: a call that throws is not kept, another road is refused", "[approach]") {
  Scenario s = approach_scenario();
  const auto [x0, x1] = wheel_path(s, crossing_end_time(s));
  const auto road = make_road_profile(s.road, x0 - 10.0, x1 + 10.0);
  const auto other_road = make_road_profile(s.road, x0 - 20.0, x1 + 20.0);
  const Vehicle car(std::get<VehicleSpec>(s.load));
  const Traffic traffic(car, s.motion);
  VehicleOnRoadSystem system(traffic, *road);
  auto integrator = make_integrator(s.solver.integrator);
  State start;
  start.u = Vector::Zero(system.n_dofs());
  start.v = Vector::Zero(system.n_dofs());
  start.a = Vector::Zero(system.n_dofs());
  integrator->initialize(system, start);
  const auto propagator = ApproachPropagator::extract(system, *integrator, s.solver.dt);
  REQUIRE(propagator);
  const Vector bounds = Vector::Constant(system.n_dofs(), 1e3);

  struct Refusing final : Observer {
    void observe(const State&) override { throw std::runtime_error("refused"); }
  } refusing;
  struct Counting final : Observer {
    long n = 0;
    void observe(const State&) override { ++n; }
  } counting;

  ApproachMemo memo(*road);
  State state = start;
  CHECK_THROWS_AS(memo.advance(*propagator, state, 100, 0.0, bounds, refusing, "wilson"),
                  std::runtime_error);
  state = start;
  memo.advance(*propagator, state, 100, 0.0, bounds, counting, "wilson");
  CHECK(memo.n_computed() == 1);
  CHECK(memo.n_replayed() == 0);
  CHECK(counting.n == 100);
  State again = start;
  memo.advance(*propagator, again, 100, 0.0, bounds, counting, "wilson");
  CHECK(memo.n_replayed() == 1);
  CHECK(counting.n == 200);
  CHECK(again.step == state.step);
  CHECK((again.u.array() == state.u.array()).all());
  CHECK((again.a.array() == state.a.array()).all());

  ApproachMemo elsewhere(*other_road);
  state = start;
  CHECK_THROWS_AS(elsewhere.advance(*propagator, state, 100, 0.0, bounds, counting, "wilson"),
                  PreconditionError);
}
