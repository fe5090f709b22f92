// One crossing at library level: the road reaches every time the integrator evaluates, the
// approach is taken where the integrator can resume, the probes are the history's columns.
#include "vbi/analysis/crossing.hpp"

#include <catch2/catch.hpp>

#include "vbi/core/error.hpp"

using namespace vbi;

TEST_CASE("crossing: the road reaches Wilson's last evaluation at t + theta dt", "[analysis]") {
  // Before the parameters refactor this case stopped at its last step: the generated road ended
  // at the front axle's final position, but Wilson evaluates the last step θΔt past t_{N-1}.
  Scenario s;
  s.road.source = Iso8608RoadSource{};
  s.motion.start = -5.0;
  s.solver.dt = 0.002;
  const double end = crossing_end_time(s);
  const long n = step_count(end, s.solver.dt);
  const auto [x0, x1] = wheel_path(s, end);
  CHECK(x0 == Approx(-5.0 - 5.5));
  const double theta = std::get<WilsonOptions>(s.solver.integrator).theta;
  CHECK(x1 == Approx(-5.0 + 20.0 * (static_cast<double>(n - 1) + theta) * 0.002).epsilon(1e-14));
  CrossingResult r;
  REQUIRE_NOTHROW(r = simulate_crossing(s));
  CHECK(r.n_steps == n);
  CHECK(r.history.n_rows() == static_cast<std::size_t>(n + 1));
}

TEST_CASE("crossing: approach only where the integrator can resume, probes name the columns",
          "[analysis]") {
  Scenario s;
  s.motion.start = -20.0;  // 1 s of approach at 20 m/s
  const CrossingResult wilson = simulate_crossing(s);
  CHECK(wilson.n_approach_steps == 998);  // floor(1000 − θ) steps before an axle could be seen
  REQUIRE(wilson.probes.size() == wilson.history.n_columns());
  for (std::size_t j = 0; j < wilson.probes.size(); ++j)
    CHECK(wilson.probes[j].name == wilson.history.columns()[j]);
  s.solver.integrator = IdaOptions{};
  s.solver.end_time = 0.05;
  CHECK(simulate_crossing(s).n_approach_steps == 0);
}

TEST_CASE("crossing: the central difference above 2/omega_max is refused before it runs",
          "[analysis]") {
  // The seed bridge's highest FE mode (0.75 m elements) is near 11.5 kHz: 2/omega_max ≈ 27.7 µs.
  Scenario s;
  s.load = MovingForceLoad{};
  s.solver.integrator = CentralDifferenceOptions{};
  s.solver.dt = 3e-5;
  try {
    simulate_crossing(s);
    FAIL("no exception");
  } catch (const SpecError& e) {
    CHECK(e.key() == "solver.dt");
    CHECK_THAT(e.allowed(), Catch::Contains("central_difference is explicit") &&
                                Catch::Contains("dt must be <= 2.7"));
  }
  s.solver.dt = 2.5e-5;  // within the limit it runs
  s.solver.end_time = 0.01;
  CHECK(simulate_crossing(s).n_steps == 400);
}

TEST_CASE("crossing: a conditionally stable step above its limit names solver.dt", "[analysis]") {
  Scenario s;
  s.load = MovingForceLoad{};
  s.solver.integrator = NewmarkOptions{1.0 / 6.0, 0.5};
  try {
    simulate_crossing(s);
    FAIL("no exception");
  } catch (const SpecError& e) {
    CHECK(e.key() == "solver.dt");
  }
}
