// Road features (road.features) against the independent modal-superposition reference of
// validation/common/modal_vbi_reference.hpp (exact sine modes, CVODE at rtol 1e-11; it shares no
// code with include/vbi and is given the features as its own point profiles r(x), r'(x) below).
//
// Problem (config.ini): the peer code's ramp example bridge, L = 25 m, EJ = 3.5e10 · 1.3901 N m²,
// μ = 18 358 kg/m, undamped, 25 m/s from the left support, point contact (road.footprint = 0; the
// FE samples the feature at road.dx = 1 mm and averages it over that spacing, which changes the
// road under the wheel by at most 1e-7 m here). Cases:
//   (a) T1 quarter car over a 10 mm ramp from L/3 to L/2 (docs/guide/crossings.md plots it);
//   (b) T1 with tyre damping c_t = 2e3 N s/m over a 20 mm cosine bump 0.5 m long at x = 10 m
//       (the slope enters through c_t v r'(x));
//   (c) the peer's sprung mass (5 750 kg, 1 595 kN/m, 400 kN s/m) over the ramp seen through a
//       0.24 m tyre patch: vbi's quarter car with a light, stiff wheel (5 700 + 50 kg, k_t =
//       2e9 N/m, dt = 0.2 ms) against the reference's rigid-tyre sprung mass, the model the peer
//       uses. (At point contact the rigid model's damper meets the ramp's kinks as jumps of the
//       body's acceleration, which a wheel of any mass smooths.)
// Measure: max_t |FE − ref| / max_t |ref| over the crossing of the midspan deflection w(L/2), the
// body acceleration y_s'' and (a, b) the axle acceleration y_u''.
// Tolerances (the coupled_modal case's, docs/theory.md §8.5, at Δt = 1 ms): w and y_s'' within
// 0.2 %, y_u'' within 3 %; (b) at Δt = 0.25 ms (the bump lasts 20 steps of 1 ms) w 0.1 %, y_s''
// 0.2 %, y_u'' 1 %, and second order (the 1 ms errors at least 8 times the 0.25 ms ones);
// (c) w within 0.5 % and y_s'' within 5 %: the wheel lags the road by about c_s / k_t = 0.2 ms
// against the 9.6 ms over which the patch turns the ramp's slope. Measured: validation/README.md.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "common/modal_vbi_reference.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double length = 25.0;  ///< [m]

/// The point profiles the reference rides over, written from their definitions.
ref::RoadProfile ramp_profile() {
  const double x0 = length / 3, x1 = length / 2, h = 0.01;
  return {[=](double x) { return x <= x0 ? 0.0 : x >= x1 ? h : h * (x - x0) / (x1 - x0); },
          [=](double x) { return x > x0 && x < x1 ? h / (x1 - x0) : 0.0; }};
}

/// The ramp averaged over a tyre patch of `patch` [m]: (R(x + b/2) - R(x - b/2)) / b with R the
/// ramp's antiderivative; its slope is (r(x + b/2) - r(x - b/2)) / b. (Without a patch the rigid
/// sprung mass's damper meets the ramp's kinks as jumps of its acceleration, which a wheel of any
/// mass smooths.)
ref::RoadProfile averaged_ramp_profile(double patch) {
  const double x0 = length / 3, x1 = length / 2, h = 0.01, l = x1 - x0;
  const ref::RoadProfile point = ramp_profile();
  const auto antiderivative = [=](double s) {
    if (s <= x0) return 0.0;
    if (s <= x1) return h * (s - x0) * (s - x0) / (2 * l);
    return h * (l / 2 + (s - x1));
  };
  return {[=](double x) {
            return (antiderivative(x + patch / 2) - antiderivative(x - patch / 2)) / patch;
          },
          [=](double x) {
            return (point.elevation(x + patch / 2) - point.elevation(x - patch / 2)) / patch;
          }};
}

ref::RoadProfile bump_profile() {
  const double x0 = 10.0, l = 0.5, h = 0.02;
  return {[=](double x) {
            return x <= x0 || x >= x0 + l ? 0.0 : 0.5 * h * (1 - std::cos(2 * pi * (x - x0) / l));
          },
          [=](double x) {
            return x <= x0 || x >= x0 + l ? 0.0 : 0.5 * h * 2 * pi / l * std::sin(2 * pi * (x - x0) / l);
          }};
}

Config base_config() {
  return Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/road_features/config.ini",
                              {});
}

struct RelativeMax {
  double diff = 0, peak = 0;
  void add(double fe, double reference) {
    diff = std::max(diff, std::abs(fe - reference));
    peak = std::max(peak, std::abs(reference));
  }
  double value() const { return diff / peak; }
};

struct Errors {
  double deflection = 0, body = 0, axle = 0;
};

/// FE crossing of `config` against the reference with `vehicle` over `road`, sampled every FE
/// step. The axle is compared only where the reference has one (not a rigid tyre).
Errors compare(const Config& config, const ref::RigidBodyVehicle& vehicle,
               const ref::RoadProfile& road) {
  const Scenario s = read_scenario(config);
  const Bridge bridge(s.beam, s.damping);
  const auto profile = make_road_profile(s.road, -1.0, length + 1.0);
  const CrossingResult fe = simulate_crossing(bridge, s, *profile);
  const HistoryTable& h = fe.history;
  std::vector<double> times;
  for (std::size_t row = 0; row < h.n_rows(); ++row) times.push_back(h(row, h.column_index("t")));

  ref::ModalVbiProblem p;
  p.beam = {length, s.beam.youngs_modulus * s.beam.second_moment_of_area, s.beam.mass_per_length};
  p.n_modes = 20;
  p.vehicle = vehicle;
  p.speed = s.motion.speed;
  p.front_axle_start = s.motion.start;
  p.road = road;
  p.gravity = 9.81;
  const ref::ModalVbiHistory r = ref::solve_modal_vbi(p, times);

  RelativeMax w, body, axle;
  for (std::size_t row = 0; row < h.n_rows(); ++row) {
    w.add(h(row, h.column_index("bridge_mid_disp")), r.midspan_displacement[row]);
    body.add(h(row, h.column_index("body_acc")), r.body_acceleration[row]);
    if (!vehicle.axles.front().rigid_tyre())
      axle.add(h(row, h.column_index("axle1_acc")), r.axle_acceleration[0][row]);
  }
  return {w.value(), body.value(), vehicle.axles.front().rigid_tyre() ? 0.0 : axle.value()};
}

ref::RigidBodyVehicle t1(double tyre_damping) {
  return ref::quarter_car(16200, 700, 4e5, 1e4, 1.75e6, tyre_damping);
}

}  // namespace

TEST_CASE("road features: T1 over the 10 mm ramp from L/3 to L/2 against the modal reference",
          "[validation]") {
  for (const char* integrator : {"wilson", "newmark"}) {
    Config config = base_config();
    config.set("solver.integrator", integrator);
    const Errors e = compare(config, t1(0.0), ramp_profile());
    INFO(integrator << ": w " << e.deflection << ", y_s'' " << e.body << ", y_u'' " << e.axle);
    CHECK(e.deflection < 2e-3);
    CHECK(e.body < 2e-3);
    CHECK(e.axle < 3e-2);
  }
}

TEST_CASE("road features: T1 with tyre damping over a cosine bump against the modal reference",
          "[validation]") {
  std::vector<Errors> errors;
  for (const char* dt : {"1e-3", "2.5e-4"}) {
    Config config = base_config();
    config.set("road.features", "bump:10:0.5:0.02");
    config.set("vehicle.tyre_damping", "2e3");
    config.set("solver.dt", dt);
    errors.push_back(compare(config, t1(2e3), bump_profile()));
    const Errors& e = errors.back();
    INFO("dt " << dt << ": w " << e.deflection << ", y_s'' " << e.body << ", y_u'' " << e.axle);
    CHECK(e.axle < 3e-2);
  }
  // The bump lasts 20 steps of 1 ms: there w and y_s'' are 0.4 % and 1.3 % off, a time-step error
  // of second order (x 13 and x 15 smaller at 0.25 ms).
  CHECK(errors[1].deflection < 1e-3);
  CHECK(errors[1].body < 2e-3);
  CHECK(errors[1].axle < 1e-2);
  CHECK(errors[0].deflection / errors[1].deflection > 8.0);
  CHECK(errors[0].body / errors[1].body > 8.0);
}

TEST_CASE("road features: the peer's sprung mass over the ramp, as a light stiff wheel",
          "[validation]") {
  Config config = base_config();
  config.set("vehicle.body_mass", "5700");  // with the wheel, the 5 750 kg
  config.set("vehicle.suspension_stiffness", "1.595e6");
  config.set("vehicle.suspension_damping", "4e5");
  config.set("vehicle.axle_mass", "50");
  config.set("vehicle.tyre_stiffness", "2e9");
  config.set("solver.dt", "2e-4");
  config.set("road.footprint", "0.24");
  const Errors e = compare(config, ref::sprung_mass(5750, 1.595e6, 4e5), averaged_ramp_profile(0.24));
  INFO("w " << e.deflection << ", y_s'' " << e.body);
  CHECK(e.deflection < 5e-3);
  CHECK(e.body < 5e-2);
}
