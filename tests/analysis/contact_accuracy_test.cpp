// Wilson-theta's contact accuracy: the overshoot of the single-DOF model (none while the step
// resolves the tyre, about 0.23 omega dt past it), the seed and published stiff-tyre cases
// accepted, and the tyre of 1e14 N/m at 1 ms refused naming solver.dt and a step that passes.
#include "vbi/analysis/contact_accuracy.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../support/input_error.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

/// The seed half car on the seed bridge with every tyre of `tyre_stiffness` [N/m].
Scenario seed_with_tyres(double tyre_stiffness, double dt) {
  Scenario s;
  for (Axle& a : std::get<VehicleSpec>(s.load).axles) a.tyre_stiffness = tyre_stiffness;
  s.solver.dt = dt;
  return s;
}

ContactResolution resolution_of(const Scenario& s) {
  const ScenarioTraffic t = scenario_traffic(s);
  return contact_resolution(s, *t.traffic, crossing_end_time(s));
}

}  // namespace

TEST_CASE("contact accuracy: Wilson-theta's kink response overshoots only past the resolved step",
          "[analysis]") {
  const double theta = WilsonTheta::default_theta;
  // Resolved: the discrete force stays within the exact response m omega dV.
  for (const double omega_dt : {0.05, 0.5, 1.0, 2.0, 3.0}) {
    INFO("omega dt " << omega_dt);
    CHECK(wilson_kink_overshoot(theta, omega_dt) <= 1.0);
  }
  // Unresolved: the force grows like c omega dt, c = 0.23 at the optimal theta (docs/theory.md
  // §4.11), so the error is c k_t dt dV whatever the axle's mass.
  CHECK(wilson_kink_overshoot(theta, 4.0) > 1.0);
  for (const double omega_dt : {100.0, 1000.0})
    CHECK(wilson_kink_overshoot(theta, omega_dt) / omega_dt == Approx(0.23).epsilon(0.05));
}

TEST_CASE("contact accuracy: the seed, published stiff tyres and Newmark pass, 1e14 N/m is refused",
          "[analysis]") {
  CHECK(resolution_of(seed_with_tyres(1.75e6, 1e-3)).wheel == -1);
  // The Yang-Lin-Yau case's nearly massless, very stiff link (validation/yang_lin_yau).
  Scenario yly;
  VehicleSpec& v = std::get<VehicleSpec>(yly.load);
  v = find_vehicle_preset("quarter_car")->spec;
  v.body_mass = 1000.0;
  v.axles.front().unsprung_mass = 1e-2;
  v.axles.front().suspension_stiffness = 1e5;
  v.axles.front().tyre_stiffness = 1e9;
  CHECK(resolution_of(yly).wheel == -1);

  const Scenario stiff = seed_with_tyres(1e14, 1e-3);
  const ContactResolution r = resolution_of(stiff);
  REQUIRE(r.wheel >= 0);
  CHECK(r.omega_dt == Approx(std::sqrt(1e14 / 700.0) * 1e-3));
  CHECK(r.force_error > r.static_load);
  // The step it names passes.
  REQUIRE(r.largest_step > 0.0);
  CHECK(resolution_of(seed_with_tyres(1e14, r.largest_step)).wheel == -1);
  const std::string message = test::input_error_message([&] { simulate_crossing(stiff); });
  CHECK_THAT(message, Catch::StartsWith("solver.dt = '0.001': Wilson-theta does not resolve"));
  CHECK_THAT(message, Catch::Contains("dt <= "));

  Scenario newmark = stiff;
  newmark.solver.integrator = NewmarkOptions{};
  CHECK(resolution_of(newmark).wheel == -1);
}
