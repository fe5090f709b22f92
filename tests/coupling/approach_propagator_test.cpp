// The approach as a fixed recurrence (coupling/approach_propagator.hpp) against stepping the
// integrator on the vehicle-only system, which it must reproduce to rounding.
#include "vbi/coupling/approach_propagator.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "../support/vehicles.hpp"
#include "vbi/core/error.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/time/bathe.hpp"
#include "vbi/time/central_difference.hpp"
#include "vbi/time/generalized_alpha.hpp"
#include "vbi/time/hht_alpha.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

/// Every observed state, copied.
struct Trace final : Observer {
  std::vector<State> states;
  void observe(const State& s) override { states.push_back(s); }
};

SampledProfile class_b_road() {
  Iso8608Spec iso;
  iso.psd_level = 64e-6;  // class B's geometric mean [m^3]
  iso.x_begin = -120.0;
  iso.x_end = 10.0;
  return Iso8608Generator(iso).generate(7);
}

State at_rest(Index n) {
  State s;
  s.u = Vector::Zero(n);
  s.v = Vector::Zero(n);
  s.a = Vector::Zero(n);
  return s;
}

/// The largest |difference| of u, v and a between `a` and `b` over the largest |value| of each.
double relative_difference(const State& x, const State& y, const Trace& scale) {
  double du = 0, dv = 0, da = 0, su = 0, sv = 0, sa = 0;
  for (const State& s : scale.states) {
    su = std::max(su, s.u.cwiseAbs().maxCoeff());
    sv = std::max(sv, s.v.cwiseAbs().maxCoeff());
    sa = std::max(sa, s.a.cwiseAbs().maxCoeff());
  }
  du = (x.u - y.u).cwiseAbs().maxCoeff() / su;
  dv = (x.v - y.v).cwiseAbs().maxCoeff() / sv;
  da = (x.a - y.a).cwiseAbs().maxCoeff() / sa;
  return std::max({du, dv, da});
}

/// 4 000 steps of dt = 1 ms from rest at x = -100 m at 25 m/s, both ways; the worst relative
/// difference of any observed state.
double propagated_against_stepped(const Vehicle& vehicle, Integrator& stepped,
                                  Integrator& propagated) {
  const SampledProfile road = class_b_road();
  const VehicleMotion motion{25.0, -100.0};
  const double dt = 1e-3;
  const long n = 4000;
  VehicleOnRoadSystem system(vehicle, road, motion);
  const Index nv = system.n_dofs();

  State reference = at_rest(nv);
  Trace reference_trace;
  integrate(system, stepped, reference, dt, n, reference_trace);

  State state = at_rest(nv);
  propagated.initialize(system, state);
  const auto propagator = ApproachPropagator::extract(system, propagated, dt);
  REQUIRE(propagator);
  Trace trace;
  trace.observe(state);
  const Vector bounds = Vector::Constant(nv, 1e3);
  propagator->advance(state, n, 0.0, bounds, trace, propagated.name());
  REQUIRE(trace.states.size() == reference_trace.states.size());
  double worst = 0;
  for (std::size_t i = 0; i < trace.states.size(); ++i) {
    CHECK(trace.states[i].step == reference_trace.states[i].step);
    CHECK(trace.states[i].t == Approx(reference_trace.states[i].t).margin(1e-12));
    worst = std::max(worst,
                     relative_difference(trace.states[i], reference_trace.states[i], reference_trace));
  }
  CHECK(state.t == reference.t);
  return worst;
}

/// A preset at 20 m/s from x = -100 m on the class B road, at rest.
struct OnRoad {
  explicit OnRoad(const char* preset)
      : car(find_vehicle_preset(preset)->spec),
        system(car, road, VehicleMotion{20.0, -100.0}),
        state(at_rest(system.n_dofs())) {}
  const SampledProfile road = class_b_road();
  const Vehicle car;
  VehicleOnRoadSystem system;
  State state;
};

/// An integrator that evaluates the system twice a step (as a predictor–corrector would).
class TwoEvaluations final : public Integrator {
 public:
  void resume(SecondOrderSystem& system, State&) override { r_.setZero(system.n_dofs()); }
  void step(SecondOrderSystem& system, double dt, State& s) override {
    system.residual(s.t + dt / 2, s.u, s.v, s.a, r_);
    system.residual(s.t + dt, s.u, s.v, s.a, r_);
    s.t += dt;
    ++s.step;
  }
  std::string name() const override { return "two evaluations"; }

 private:
  Vector r_;
};

}  // namespace

// Rounding only: each step of either form rounds at ~1e-16 of the state, and the vehicle's
// damped modes do not amplify it (the recurrence's spectral radius is < 1), so 4 000 steps stay
// many orders below 1e-11 of the largest value.
TEST_CASE("approach propagator: Wilson-theta and Newmark to rounding, fixed and any size",
          "[approach]") {
  const std::vector<Vehicle> vehicles = {
      Vehicle(find_vehicle_preset("quarter_car")->spec),   // 6 states, 1 wheel: fixed size
      Vehicle(find_vehicle_preset("half_car")->spec),      // 12 states, 2 wheels: fixed size
      Vehicle(vbi::test::three_axle_truck(2e3)),           // any size
      Vehicle(preset_vehicle(*find_vehicle_preset("tractor_semitrailer")))};  // hinged
  for (const Vehicle& vehicle : vehicles) {
    INFO(vehicle.n_dofs() << " DOFs");
    WilsonTheta wilson_a(1.420815), wilson_b(1.420815);
    CHECK(propagated_against_stepped(vehicle, wilson_a, wilson_b) < 1e-11);
    Newmark newmark_a(0.25, 0.5), newmark_b(0.25, 0.5);
    CHECK(propagated_against_stepped(vehicle, newmark_a, newmark_b) < 1e-11);
  }
}

TEST_CASE("approach propagator: generalized-alpha, HHT-alpha and the central difference too",
          "[approach]") {
  const std::vector<Vehicle> vehicles = {Vehicle(find_vehicle_preset("quarter_car")->spec),
                                         Vehicle(vbi::test::three_axle_truck(2e3))};
  for (const Vehicle& vehicle : vehicles) {
    INFO(vehicle.n_dofs() << " DOFs");
    GeneralizedAlpha alpha_a(chung_hulbert_parameters(0.8)), alpha_b(chung_hulbert_parameters(0.8));
    CHECK(propagated_against_stepped(vehicle, alpha_a, alpha_b) < 1e-11);
    GeneralizedAlpha hht_a(hht_parameters(-0.2), "hht"), hht_b(hht_parameters(-0.2), "hht");
    CHECK(propagated_against_stepped(vehicle, hht_a, hht_b) < 1e-11);
  }
  // The central difference within its limit (the quarter car's stiffest mode, the tyre, is below
  // 2/Δt = 2000 rad/s at 1 ms).
  CentralDifference central_a, central_b;
  CHECK(propagated_against_stepped(Vehicle(find_vehicle_preset("quarter_car")->spec), central_a,
                                   central_b) < 1e-11);
}

TEST_CASE("approach propagator: the evaluation time is the integrator's", "[approach]") {
  OnRoad car("half_car");
  WilsonTheta wilson(1.5);
  wilson.initialize(car.system, car.state);
  CHECK(ApproachPropagator::extract(car.system, wilson, 2e-3)->evaluation_offset() ==
        Approx(3e-3).epsilon(1e-15));
  Newmark newmark(0.25, 0.5);
  newmark.initialize(car.system, car.state);
  CHECK(ApproachPropagator::extract(car.system, newmark, 2e-3)->evaluation_offset() == 2e-3);
  // Generalized-α at t + (1 − α_f)Δt: ρ∞ = 0.8 gives α_f = 4/9.
  GeneralizedAlpha alpha(chung_hulbert_parameters(0.8));
  alpha.initialize(car.system, car.state);
  CHECK(ApproachPropagator::extract(car.system, alpha, 2e-3)->evaluation_offset() ==
        Approx(2e-3 * 5.0 / 9.0).epsilon(1e-14));
}

TEST_CASE("approach propagator: refused for a step that evaluates the system twice",
          "[approach]") {
  OnRoad car("half_car");
  TwoEvaluations two;
  two.resume(car.system, car.state);
  CHECK(ApproachPropagator::extract(car.system, two, 1e-3) == nullptr);
  BatheComposite bathe;  // its two sub-steps
  bathe.initialize(car.system, car.state);
  CHECK(ApproachPropagator::extract(car.system, bathe, 1e-3) == nullptr);
}

TEST_CASE("approach propagator: observes from a time on, and any state past the bounds",
          "[approach]") {
  OnRoad car("quarter_car");
  VehicleOnRoadSystem& system = car.system;
  State& s = car.state;
  WilsonTheta wilson(1.420815);
  wilson.initialize(system, s);
  const auto propagator = ApproachPropagator::extract(system, wilson, 1e-3);
  Trace late;
  propagator->advance(s, 1000, 0.8 - 5e-4, Vector::Constant(2, 1e3), late, "wilson");
  REQUIRE(late.states.size() == 201);  // t = 0.8 .. 1.0
  CHECK(late.states.front().step == 800);
  CHECK(late.states.back().step == 1000);
  // Bounds every displacement exceeds after the first few steps: each such state is observed.
  Trace all;
  State r = at_rest(system.n_dofs());
  wilson.initialize(system, r);
  propagator->advance(r, 100, 1e9, Vector::Constant(2, 0.0), all, "wilson");
  CHECK(all.states.size() >= 95);
  CHECK_THROWS_AS(propagator->advance(r, 1, 0.0, Vector::Constant(3, 1.0), all, "wilson"),
                  PreconditionError);
}
