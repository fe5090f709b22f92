// A vehicle starts at rest in static equilibrium on the road under its wheels (docs/theory.md
// §1.5): at t = 0 its accelerations vanish and its tyres carry the static axle loads, on an
// ISO 8608 road, on a road replayed from a file, and on the bridge itself. The references are
// statics by hand (lever rule, the simply supported beam under point loads), not the solver.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "vbi/analysis/crossing.hpp"

using namespace vbi;

namespace {

// The half-car preset by hand: body 16200 kg midway between axles at ±2.75 m, axles 700 kg.
constexpr double g = 9.81, body_mass = 16200.0, axle_mass = 700.0;

double value(const CrossingResult& r, const std::string& column, std::size_t row = 0) {
  return r.history(row, r.history.column_index(column));
}

// Every vehicle acceleration of the row-0 state is zero, to round-off [m/s^2, rad/s^2].
void check_vehicle_at_rest(const CrossingResult& r, int n_axles, bool pitch) {
  CHECK(std::abs(value(r, "body_acc")) < 1e-9);
  if (pitch) CHECK(std::abs(value(r, "body_pitch_acc")) < 1e-9);
  for (int i = 1; i <= n_axles; ++i)
    CHECK(std::abs(value(r, "axle" + std::to_string(i) + "_acc")) < 1e-9);
}

Scenario short_run(double start) {
  Scenario s;
  s.motion.start = start;
  s.solver.dt = 0.001;
  s.solver.end_time = 0.01;
  return s;
}

std::shared_ptr<MeasuredProfile> bumpy_file_profile() {
  // A replayed profile with a step-like bump under the rear axle and a ramp under the front.
  auto p = std::make_shared<MeasuredProfile>();
  p->source = "test";
  for (int k = 0; k <= 400; ++k) {
    const double x = -20.0 + 0.1 * k;
    p->x.push_back(x);
    p->elevation.push_back(0.004 * std::sin(1.7 * x) + 0.002 * std::cos(4.1 * x) +
                           (x > -11.0 && x < -10.0 ? 0.01 : 0.0));
  }
  return p;
}

}  // namespace

TEST_CASE("static start: a half car on rough roads starts with zero acceleration, static loads",
          "[analysis]") {
  const double w_axle = body_mass * g / 2 + axle_mass * g;  // lever rule, CoG midway [N]
  for (const std::string road : {"iso8608", "file"}) {
    Scenario s = short_run(-5.0);
    if (road == "iso8608") {
      Iso8608RoadSource iso;
      iso.iso.psd_level = 256e-6;  // class C: a rough road
      iso.iso.seed = 3;
      s.road.source = iso;
    } else {
      s.road.source = MeasuredRoadSource{bumpy_file_profile(), 0.01};
    }
    const CrossingResult r = simulate_crossing(s);
    INFO(road);
    REQUIRE(r.n_approach_steps > 0);
    // The road under the wheels is not flat (else the test shows nothing).
    CHECK(std::abs(value(r, "road1") - value(r, "road2")) > 1e-4);
    check_vehicle_at_rest(r, 2, true);
    for (int i = 1; i <= 2; ++i) {
      const std::string n = std::to_string(i);
      CHECK(value(r, "contact" + n + "_force") == Approx(w_axle).epsilon(1e-12));
      // Each wheel at its road elevation with the flat-road tyre compression: the DOFs are
      // measured from the flat-road equilibrium, so the axle sits at the road elevation.
      CHECK(value(r, "axle" + n + "_disp") == Approx(value(r, "road" + n)).margin(1e-13));
    }
  }
}

TEST_CASE("static start: a three-axle vehicle on a rough road balances its weight and moment",
          "[analysis]") {
  // Statically indeterminate: the road shares the load out unevenly, but the tyre forces still
  // carry the weight and have no moment about the body's centre of mass.
  Scenario s = short_run(-6.0);
  VehicleSpec v = find_vehicle_preset("half_car")->spec;
  v.axles = {v.axles[0], v.axles[1], v.axles[1]};
  v.axles[0].offset = 3.0, v.axles[1].offset = -1.0, v.axles[2].offset = -2.3;
  s.load = v;
  s.road.source = MeasuredRoadSource{bumpy_file_profile(), 0.01};
  for (const bool ida : {false, true}) {
    if (ida) s.solver.integrator = IdaOptions{};  // the coupled system from t = 0 (no approach)
    const CrossingResult r = simulate_crossing(s);
    INFO("ida " << ida);
    check_vehicle_at_rest(r, 3, true);
    double total = 0.0, moment = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double p = value(r, "contact" + std::to_string(i + 1) + "_force");
      total += p;
      moment += (p - axle_mass * g) * v.axles[i].offset;  // suspension forces on the body
    }
    CHECK(total == Approx((body_mass + 3 * axle_mass) * g).epsilon(1e-12));
    CHECK(std::abs(moment) < 1e-8 * body_mass * g);
    CHECK(std::abs(value(r, "contact1_force") - r.static_axle_loads[0]) > 1.0);  // shared unevenly
  }
}

TEST_CASE("static start: a vehicle starting on the bridge starts on the statically deflected deck",
          "[analysis]") {
  // Front axle at 10 m, rear at 4.5 m on the 15 m simply supported seed bridge, smooth road. The
  // half car is statically determinate: each tyre carries W, and the deck deflects as the beam
  // under two point loads (Euler–Bernoulli; the Hermite elements are exact at the nodes).
  for (const bool ida : {false, true}) {
    Scenario s = short_run(10.0);
    if (ida) s.solver.integrator = IdaOptions{};
    const CrossingResult r = simulate_crossing(s);
    INFO("ida " << ida);
    const double w_axle = body_mass * g / 2 + axle_mass * g;
    const double L = 15.0, EI = s.beam.youngs_modulus * s.beam.second_moment_of_area, x = L / 2;
    double deflection = 0.0;  // downward [m]
    for (const double a : {10.0, 4.5}) {
      const double b = L - a;
      deflection += x <= a ? w_axle * b * x * (L * L - b * b - x * x) / (6 * EI * L)
                           : w_axle * a * (L - x) * (L * L - a * a - (L - x) * (L - x)) /
                                 (6 * EI * L);
    }
    CHECK(value(r, "bridge_mid_disp") == Approx(-deflection).epsilon(1e-9));
    CHECK(std::abs(value(r, "bridge_mid_acc")) < 1e-8);
    check_vehicle_at_rest(r, 2, true);
    CHECK(value(r, "contact1_force") == Approx(w_axle).epsilon(1e-10));
    CHECK(value(r, "contact2_force") == Approx(w_axle).epsilon(1e-10));
  }
}
