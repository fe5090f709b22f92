// Several vehicles at once (docs/theory.md §1.4) against runs of one vehicle each:
//
// (a) Superposition of moving forces. The bridge is linear and a moving force has no dynamics, so
//     the response to two forces at once is the sum of the responses to each alone, whatever
//     their motions: a 100 kN force forward at 20 m/s from x = 0, and a 60 kN force backward at
//     25 m/s from x = 19 m (4 m beyond the right support) starting at t0 = 0.1 s. The three runs
//     share the bridge, the integrator (Wilson-θ, the default; and Newmark) and Δt = 1 ms, and end
//     at the same time (solver.end = the pair's exit). Compared: every bridge column (midspan and
//     quarter-point deflection and acceleration) and a deck sensor's moment at 5 m, at every row.
//     Reference: the sum of the two single-force runs, computed by the same code. Tolerance: the
//     integrators are linear in the load, so only round-off separates them, amplified in the
//     accelerations by the condition of the effective matrix (the mesh's highest modes): 1e-9 of
//     each column's peak (measured ~1e-10 for the accelerations, ~1e-12 for the deflections:
//     validation/README.md).
// (b) A vehicle that enters only after the first has left. A half car (vehicle 1, forward, 20 m/s
//     from 5 m before the bridge) and a three-axle truck standing 40 m before the bridge that starts
//     at t0 = 1.5 s at 25 m/s, on a class A road. Until the truck's front axle reaches the bridge
//     (t2 = 1.5 + 40/25 s) nothing couples it to the bridge: compared over the rows whose time
//     step evaluated the system only before t2 (t + θΔt < t2 for Wilson-θ) are every
//     column of vehicle 1 and of the bridge with the half car's run alone, and every v2_ column
//     with the truck's run alone (the truck as vehicle 1 of its own scenario, same start time).
//     Reference: those single runs (same code, same road, same Δt). Tolerance 1e-9 of each
//     column's peak (the approach is integrated by different systems in the joint and the single
//     runs, so the agreement is to round-off, not bit for bit). From t2 on the truck meets the
//     deck still vibrating from the half car: the difference there is reported, not bounded.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../../tests/support/vehicles.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/time/integrator_registry.hpp"

using namespace vbi;

namespace {

double peak(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

/// max over rows [0, rows) of |a − b| / max |b| over the same rows (0 when b is zero there).
double relative_difference(const std::vector<double>& a, const std::vector<double>& b,
                           std::size_t rows) {
  double d = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return scale > 0.0 ? d / scale : d;
}

}  // namespace

TEST_CASE("traffic (a): two moving forces, one backward, are the sum of each alone",
          "[validation][traffic]") {
  const auto integrator = GENERATE(as<std::string>{}, "wilson", "newmark");
  Scenario base;
  base.load = MovingForceLoad{1e5};
  base.motion = VehicleMotion{20.0, 0.0};
  if (integrator == "newmark") base.solver.integrator = NewmarkOptions{0.25, 0.5};
  base.sensors.sensors = {{"s5", 5.0}};
  base.sensors.quantities = {SensorQuantity::moment};

  Scenario second = base;  // the backward force, as vehicle 1 of its own scenario
  second.load = MovingForceLoad{6e4};
  second.motion = VehicleMotion{25.0, 19.0};
  second.motion.direction = Direction::backward;
  second.motion.start_time = 0.1;

  Scenario both = base;
  both.traffic.push_back({second.load, second.motion});
  const double end = crossing_end_time(both);
  CHECK(end == Approx(std::max(15.0 / 20.0, 0.1 + 19.0 / 25.0)));
  for (Scenario* s : {&base, &second, &both}) s->solver.end_time = end;

  const CrossingResult a = simulate_crossing(base);
  const CrossingResult b = simulate_crossing(second);
  const CrossingResult ab = simulate_crossing(both);
  REQUIRE(a.history.n_rows() == ab.history.n_rows());
  REQUIRE(b.history.n_rows() == ab.history.n_rows());
  double worst = 0.0;
  for (const char* name : {"bridge_mid_disp", "bridge_mid_acc", "bridge_quarter_disp",
                           "bridge_quarter_acc", "s5_moment"}) {
    const std::vector<double> x = a.history.column(name), y = b.history.column(name);
    std::vector<double> sum(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) sum[i] = x[i] + y[i];
    const double e = relative_difference(ab.history.column(name), sum, sum.size());
    INFO(integrator << " " << name << ": " << e);
    std::printf("traffic (a) %s %s: %.2e\n", integrator.c_str(), name, e);
    CHECK(e <= 1e-9);
    worst = std::max(worst, e);
  }
  std::printf("traffic (a) %s: superposition error %.2e of the peak (tolerance 1e-9)\n",
              integrator.c_str(), worst);
  // The second force's position column: x0 − v (t − t0) after t0.
  const auto t = ab.history.column("t");
  const auto x2 = ab.history.column("v2_x_front");
  for (std::size_t i = 0; i < t.size(); i += 97)
    CHECK(x2[i] == Approx(t[i] <= 0.1 ? 19.0 : 19.0 - 25.0 * (t[i] - 0.1)).margin(1e-12));
}

TEST_CASE("traffic (b): a vehicle entering after the first left equals each run alone until "
          "it enters",
          "[validation][traffic]") {
  Iso8608RoadSource road;
  road.iso.psd_level = iso8608_class_level('A');
  road.iso.seed = 5;
  Scenario first;
  first.load = find_vehicle_preset("half_car")->spec;
  first.motion = VehicleMotion{20.0, -5.0};
  first.road.source = road;

  Scenario truck = first;  // the truck alone, as vehicle 1 of its own scenario
  truck.load = test::three_axle_truck(2e3);
  truck.motion = VehicleMotion{25.0, -40.0};
  truck.motion.start_time = 1.5;

  Scenario both = first;
  both.traffic.push_back({truck.load, truck.motion});
  const double end = crossing_end_time(both);
  const double first_exit = crossing_end_time(first);
  for (Scenario* s : {&first, &truck, &both}) s->solver.end_time = end;
  // One road for all three: the joint run's path covers both single runs'.
  const auto [x0, x1] = wheel_path(both, end);
  const auto profile = make_road_profile(both.road, x0, x1);
  const Bridge bridge(both.beam, both.damping);
  const CrossingResult r1 = simulate_crossing(bridge, first, *profile);
  const CrossingResult r2 = simulate_crossing(bridge, truck, *profile);
  const CrossingResult r12 = simulate_crossing(bridge, both, *profile);
  const double t2 = 1.5 + 40.0 / 25.0;  // the truck's front axle at x = 0
  // The half car has left before the truck enters: (15 + 5.5 + 5)/20 = 1.275 s < t2.
  REQUIRE(first_exit < t2);
  // Row i comes from a step that evaluates the system up to t_i + (lead − 1) Δt (Wilson-θ: θ − 1
  // beyond t_i): compared are the rows whose step saw the truck's front axle before x = 0.
  const auto t = r12.history.column("t");
  const double lead = integrator_traits(both.solver.integrator).evaluation_lead;
  std::size_t rows = 0;
  while (rows < t.size() && t[rows] + lead * both.solver.dt < t2) ++rows;
  REQUIRE(rows > 100);
  REQUIRE(rows < t.size());

  double worst = 0.0, after = 0.0;
  // Vehicle 1 and the bridge against the half car alone.
  for (const std::string& name : r1.history.columns()) {
    if (name == "t") continue;
    const double e = relative_difference(r12.history.column(name), r1.history.column(name), rows);
    INFO(name << ": " << e);
    CHECK(e <= 1e-9);
    worst = std::max(worst, e);
  }
  // The truck's columns against the truck alone (its x_front is v2_x_front).
  for (const std::string& name : r2.history.columns()) {
    if (name == "t" || name.rfind("bridge_", 0) == 0) continue;
    const std::vector<double> joint = r12.history.column("v2_" + name);
    const std::vector<double> alone = r2.history.column(name);
    const double e = relative_difference(joint, alone, rows);
    INFO("v2_" << name << ": " << e);
    CHECK(e <= 1e-9);
    worst = std::max(worst, e);
    if (name.rfind("axle", 0) == 0 && name.find("_acc") != std::string::npos) {
      double d = 0.0;
      for (std::size_t i = rows; i < joint.size(); ++i) d = std::max(d, std::abs(joint[i] - alone[i]));
      after = std::max(after, d / std::max(peak(alone), 1e-300));
    }
  }
  std::printf("traffic (b): before the truck enters (t < %.2f s) max difference %.2e of the peak "
              "(tolerance 1e-9); after, the vibrating deck changes its axle accelerations by up to "
              "%.2e of their peak\n",
              t2, worst, after);
  CHECK(after > 1e-6);  // the bridge does couple them afterwards
}
