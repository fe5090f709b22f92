// Two vehicle cases the coupled modal case (validation/coupled_modal) does not cover, against the
// same independent modal reference (validation/common/modal_vbi_reference.hpp: exact sine modes,
// CVODE at rtol 1e-11, its own vehicle equations and its own static start):
//
// 1. The start on a rough road (docs/theory.md §0, Initial state): the T2 half car with its front
//    axle at the left support and its rear axle 5.5 m back on the road, over a smooth two-wave
//    profile (amplitudes 5 and 2 mm, wavelengths 3.3 and 1.1 m) that is not flat under either
//    wheel at t = 0. Both models start the vehicle at rest in static equilibrium on the profile.
//    The reference started on the flat-road equilibrium instead differs from the FE by O(1) in the
//    axle accelerations: the comparison sees the start convention.
// 2. A 32-axle rigid vehicle (8 cars × 4 axles under one body, tests/support's rigid_train data),
//    beyond the former 11-axle cap: up to 12 wheels on the 15 m deck at once.
//
// FE: 20 elements, Newmark average acceleration, Δt = 0.5 ms, bridge Rayleigh 3 % on modes 1, 2
// (the reference gets the same α, β on its exact modes); reference 20 modes. Measure as
// validation/coupled_modal: max_t |FE − ref| / max_t |ref| of w(L/2), y_s'', θ'' and each y_ui''.
// Tolerances: w, y_s'', θ'' 2e-3 and y_u'' 3e-2 (docs/theory.md §8.5 at 1 ms; met here at 0.5 ms);
// measured values: validation/README.md.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "../../tests/support/vehicles.hpp"
#include "common/modal_vbi_reference.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

constexpr double rate = 2000.0;  // FE and reference sample rate [1/s] (Δt = 0.5 ms)

double road_elevation(double x) {
  return 0.005 * std::sin(2 * M_PI * x / 3.3 + 0.4) + 0.002 * std::sin(2 * M_PI * x / 1.1 + 1.3);
}
double road_slope(double x) {
  return 0.005 * 2 * M_PI / 3.3 * std::cos(2 * M_PI * x / 3.3 + 0.4) +
         0.002 * 2 * M_PI / 1.1 * std::cos(2 * M_PI * x / 1.1 + 1.3);
}

Scenario make_scenario(const VehicleSpec& vehicle) {
  Scenario s;
  s.load = vehicle;
  s.damping = RayleighSpec{};  // the seed's 3 % on modes 1, 2
  s.motion = VehicleMotion{20.0, 0.0};
  s.solver.integrator = NewmarkOptions{0.25, 0.5};
  s.solver.dt = 1.0 / rate;
  return s;
}

ref::ModalVbiProblem reference_problem(const Scenario& s, const Bridge& bridge) {
  ref::ModalVbiProblem p;
  p.beam = {s.beam.span_lengths.front(), s.beam.youngs_modulus * s.beam.second_moment_of_area,
            s.beam.mass_per_length};
  p.n_modes = 20;
  p.damping_ratio = ref::rayleigh_damping_ratio(
      p.beam, ref::RayleighCoefficients{bridge.rayleigh().alpha, bridge.rayleigh().beta});
  const VehicleSpec& v = *vehicle_of(s);
  p.vehicle.body_mass = v.body_mass;
  p.vehicle.pitch_inertia = v.body_pitch_inertia;
  p.vehicle.has_pitch = v.pitch;
  for (const Axle& a : v.axles)
    p.vehicle.axles.push_back({a.offset, a.unsprung_mass, a.suspension_stiffness,
                               a.suspension_damping, a.tyre_stiffness, a.tyre_damping});
  p.speed = s.motion.speed;
  p.front_axle_start = s.motion.start;
  p.gravity = v.gravity;
  return p;
}

struct Errors {
  double deflection = 0, body = 0, pitch = 0, axle = 0;  ///< axle: the worst axle
};

struct RelativeMax {
  double diff = 0, peak = 0;
  void add(double fe, double reference) {
    diff = std::max(diff, std::abs(fe - reference));
    peak = std::max(peak, std::abs(reference));
  }
  double value() const { return diff / peak; }
};

Errors compare(const CrossingResult& fe, const ref::ModalVbiHistory& r, int n_axles) {
  const HistoryTable& h = fe.history;
  RelativeMax w, body, pitch;
  std::vector<RelativeMax> axle(n_axles);
  for (std::size_t row = 0; row < h.n_rows(); ++row) {
    const double t = h(row, h.column_index("t"));
    const auto k = static_cast<std::size_t>(std::lround(t * rate));
    REQUIRE(std::abs(t - r.time.at(k)) < 1e-9);
    w.add(h(row, h.column_index("bridge_mid_disp")), r.midspan_displacement[k]);
    body.add(h(row, h.column_index("body_acc")), r.body_acceleration[k]);
    pitch.add(h(row, h.column_index("body_pitch_acc")), r.pitch_acceleration[k]);
    for (int i = 0; i < n_axles; ++i)
      axle[i].add(h(row, h.column_index("axle" + std::to_string(i + 1) + "_acc")),
                  r.axle_acceleration[i][k]);
  }
  Errors e{w.value(), body.value(), pitch.value(), 0.0};
  for (const RelativeMax& a : axle) e.axle = std::max(e.axle, a.value());
  return e;
}

std::vector<double> sample_times(double end) {
  std::vector<double> times;
  for (long k = 0; k <= std::lround(end * rate) + 1; ++k) times.push_back(k / rate);
  return times;
}

}  // namespace

TEST_CASE("vehicle start: the half car starts in equilibrium on a rough road as the reference",
          "[validation]") {
  const Scenario s = make_scenario(find_vehicle_preset("half_car")->spec);
  const Bridge bridge(s.beam, s.damping);
  const double end = crossing_end_time(s);
  const auto [x0, x1] = wheel_path(s, end);
  std::vector<double> samples;
  const double dx = 1e-3;  // linear interpolation error ≤ dx²/8 |r''| ≈ 2e-9 m
  for (double x = x0 - 0.01; x <= x1 + 0.01; x += dx) samples.push_back(road_elevation(x));
  const SampledProfile road(x0 - 0.01, dx, samples);
  const CrossingResult fe = simulate_crossing(bridge, s, road);

  ref::ModalVbiProblem p = reference_problem(s, bridge);
  p.road = {road_elevation, road_slope};
  const ref::ModalVbiHistory on_road = ref::solve_modal_vbi(p, sample_times(end));
  const Errors e = compare(fe, on_road, 2);
  INFO("w " << e.deflection << " y_s'' " << e.body << " theta'' " << e.pitch << " y_u'' "
            << e.axle);
  CHECK(e.deflection < 2e-3);
  CHECK(e.body < 2e-3);
  CHECK(e.pitch < 2e-3);
  CHECK(e.axle < 3e-2);

  // The flat-road start of earlier versions is a different problem: far outside the tolerance.
  p.start_in_profile_equilibrium = false;
  const Errors flat = compare(fe, ref::solve_modal_vbi(p, sample_times(end)), 2);
  INFO("against a flat-road start: y_u'' " << flat.axle);
  CHECK(flat.axle > 0.3);
}

TEST_CASE("vehicle start: a 32-axle rigid vehicle against the modal reference", "[validation]") {
  Scenario s = make_scenario(vbi::test::rigid_train(32, 0.0));
  // The train's axle spacings are multiples of 5 cm, so with the front axle at the support its
  // entries and exits fall on the 0.5 ms grid, where the reference's restart would sit within
  // rounding of an output time (CVODE's CV_TOO_CLOSE): start 12.3 mm before the support instead.
  s.motion.start = -0.0123;
  const Bridge bridge(s.beam, s.damping);
  const double end = crossing_end_time(s);
  const CrossingResult fe = simulate_crossing(bridge, s, SmoothRoad());
  const ref::ModalVbiHistory r = ref::solve_modal_vbi(reference_problem(s, bridge), sample_times(end));
  for (int i = 0; i < 32; ++i)
    CHECK(fe.static_axle_loads[i] == Approx(r.static_axle_load[i]).epsilon(1e-10));
  const Errors e = compare(fe, r, 32);
  INFO("w " << e.deflection << " y_s'' " << e.body << " theta'' " << e.pitch << " y_u'' "
            << e.axle);
  CHECK(e.deflection < 2e-3);
  CHECK(e.body < 2e-3);
  CHECK(e.pitch < 2e-3);
  CHECK(e.axle < 3e-2);
}
