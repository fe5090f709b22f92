// The fused step of large bridges (FusedStepIntegrator, docs/theory.md §4.8) against the
// integrators' own passes (residual, solve, corrector, the finiteness check): the same states to
// rounding (a stated tolerance) at every step of whole crossings — a wheel arriving, two and five
// wheels on the deck at once (more columns than one sweep takes), fourteen axles, interior
// supports, tyre damping, Newmark-β and Wilson-θ, the free vibration after the exit — and the same
// error at the same step for a state that is no longer finite. The sweep's SIMD kernels give the
// same bits as each other. Where the crossing takes it: make_large_bridge_integrator.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "../support/vehicles.hpp"
#include "vbi/core/error.hpp"
#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/coupling/vehicle_on_road_system.hpp"
#include "vbi/large_bridge/fused_step_integrator.hpp"
#include "vbi/large_bridge/large_bridge_integrator.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/time/time_loop.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

/// The fused step groups its products and sums differently from the integrator's passes (and a
/// compiler may contract either into FMAs differently), so the two paths agree to rounding, not to
/// the bit: each step, every component within `fused_tolerance` of the largest |component| the
/// integrator's own path has reached so far (the response's scale, growing from rest). Measured
/// over these crossings built with -march=native: at most 7.5e-11 (the fourteen-axle train's
/// velocities); without FMA contraction the two paths give the same bits. 1e-9 is the goldens'
/// tolerance of fixed-step histories (tests/golden/README.md).
constexpr double fused_tolerance = 1e-9;

/// Tracks the largest |component| of one state vector of the integrator's path.
class Scale {
 public:
  /// Adds the step's values to the scale; returns whether `fused` is within the tolerance of
  /// `general` at that scale.
  bool within(const Vector& fused, const Vector& general) {
    scale_ = std::max(scale_, general.lpNorm<Eigen::Infinity>());
    const double difference = (fused - general).lpNorm<Eigen::Infinity>();
    if (scale_ > 0.0) largest_ = std::max(largest_, difference / scale_);
    return fused.size() == general.size() && difference <= fused_tolerance * scale_;
  }
  double largest_relative() const { return largest_; }

 private:
  double scale_ = 0.0;
  double largest_ = 0.0;
};

SampledProfile class_a_road(double x_begin, double x_end) {
  Iso8608Spec spec;
  spec.x_begin = x_begin;
  spec.x_end = x_end;
  spec.seed = 7;
  return make_iso8608_profile(spec);
}

/// Steps the same crossing with the fused step (FusedStepIntegrator) and with the integrator's
/// own passes (the registry's integrator for the same `Options`); REQUIREs the states within the
/// tolerance after every step and keeps the fused path's states in `trajectory` if given.
/// Returns how many steps took the fused passes. `kernel`: the fused system's build of the first
/// sweep.
template <class Options>
long compare_crossing(const Bridge& bridge, const Traffic& traffic, const RoadProfile& road,
                      double dt, long n_steps, SweepKernel kernel = SweepKernel::automatic,
                      std::vector<State>* trajectory = nullptr) {
  BridgeSolverOptions options;
  options.sweep_kernel = kernel;
  const auto fused_solver = make_bridge_solver(bridge, options);
  VehicleBridgeSystem fused(bridge, traffic, road, fused_solver.get());
  VehicleBridgeSystem general(bridge, traffic, road);
  REQUIRE(FusedStepIntegrator::takes_fused_steps(fused));
  FusedStepIntegrator fused_integrator{Options{}};  // on any bridge past the dense inverse
  const std::unique_ptr<Integrator> general_integrator = make_integrator(Options{});
  REQUIRE(fused_integrator.name() == general_integrator->name());
  State a, b;
  a.u = Vector::Zero(fused.n_dofs());
  a.v = Vector::Zero(fused.n_dofs());
  b = a;
  fused_integrator.initialize(fused, a);
  general_integrator->initialize(general, b);
  Scale u, v, acc;
  for (long k = 0; k < n_steps; ++k) {
    const long fused_before = fused_integrator.n_fused_steps();
    fused_integrator.step(fused, dt, a);
    general_integrator->step(general, dt, b);
    INFO("step " << k + 1);
    REQUIRE(a.t == b.t);  // the same time arithmetic on both paths
    REQUIRE(a.step == b.step);
    // Until the first fused step (the bridge at rest before a wheel arrives), the plain steps
    // from the same state: the integrator's own passes, to the bit.
    if (fused_before == 0 && fused_integrator.n_fused_steps() == 0)
      REQUIRE((same_bits(a.u, b.u) && same_bits(a.v, b.v) && same_bits(a.a, b.a)));
    REQUIRE(u.within(a.u, b.u));
    REQUIRE(v.within(a.v, b.v));
    REQUIRE(acc.within(a.a, b.a));
    if (trajectory) trajectory->push_back(a);
  }
  return fused_integrator.n_fused_steps();
}

}  // namespace

TEST_CASE("fused step: a quarter car across one span, Newmark's passes to rounding",
          "[fused_step]") {
  BeamSpec spec;
  spec.span_lengths = {20.0};
  spec.elements_per_span = 60;  // 120 DOFs: past the dense inverse's 96
  const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
  const Vehicle car(find_vehicle_preset("quarter_car")->spec);
  const SampledProfile road = class_a_road(-10.0, 40.0);
  // Starts 2 m before the bridge (the bridge at rest: the general path's vehicle-only solve),
  // crosses in 1.1 s and vibrates freely 0.4 s more (no wheel on, the bridge moving).
  const long n_fused = compare_crossing<NewmarkOptions>(
      bridge, Traffic(car, VehicleMotion{20.0, -2.0}), road, 1e-3, 1500);
  CHECK(n_fused > 1300);
  CHECK(n_fused < 1500);
}

TEST_CASE("fused step: a half car over three spans with Wilson-theta", "[fused_step]") {
  BeamSpec spec;
  spec.span_lengths = {10.0, 14.0, 10.0};  // interior supports: constrained DOFs inside the band
  spec.elements_per_span = 25;
  const Bridge bridge(spec, RayleighSpec{0.02, 1, 3});
  const Vehicle car(find_vehicle_preset("half_car")->spec);
  const SampledProfile road = class_a_road(-10.0, 60.0);
  const long n_fused = compare_crossing<WilsonOptions>(
      bridge, Traffic(car, VehicleMotion{25.0, 0.0}), road, 1e-3, 1600);
  CHECK(n_fused == 1600);
}

TEST_CASE("fused step: a truck and a half car meeting, five wheels on the deck", "[fused_step]") {
  BeamSpec spec;
  spec.span_lengths = {25.0, 25.0};
  spec.elements_per_span = 40;
  const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
  const Vehicle truck(test::three_axle_truck(3e3));  // tyre damping: the convective terms
  VehicleSpec car_spec = find_vehicle_preset("half_car")->spec;
  for (Axle& axle : car_spec.axles) axle.tyre_damping = 2e3;
  const Vehicle car(car_spec);
  VehicleMotion back{22.0, 51.0};
  back.direction = Direction::backward;
  const SampledProfile road = class_a_road(-20.0, 80.0);
  const Traffic traffic({{&truck, VehicleMotion{18.0, -1.0}}, {&car, back}});
  const long n_fused = compare_crossing<NewmarkOptions>(bridge, traffic, road, 1e-3, 2500);
  CHECK(n_fused > 2400);  // the first steps: the bridge at rest, no wheel on it yet
}

TEST_CASE("fused step: a fourteen-axle vehicle (the heap algebra, four sweeps of columns)",
          "[fused_step]") {
  BeamSpec spec;
  spec.span_lengths = {30.0};
  spec.elements_per_span = 90;
  const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
  const Vehicle train(test::rigid_train(14, 1e3));
  const SampledProfile road = class_a_road(-30.0, 60.0);
  const long n_fused = compare_crossing<WilsonOptions>(
      bridge, Traffic(train, VehicleMotion{20.0, 18.0}), road, 1e-3, 800);
  CHECK(n_fused == 800);
}

TEST_CASE("fused step: a state no longer finite stops at the same step with the same error",
          "[fused_step]") {
  BeamSpec spec;
  spec.span_lengths = {20.0};
  spec.elements_per_span = 60;
  const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
  const Vehicle car(find_vehicle_preset("quarter_car")->spec);
  const SmoothRoad road;
  class Nothing final : public Observer {
   public:
    void observe(const State&) override {}
  } nothing;
  std::string messages[2];
  for (int path = 0; path < 2; ++path) {
    VehicleBridgeSystem system(bridge, Traffic(car, VehicleMotion{20.0, 5.0}), road);
    const std::unique_ptr<Integrator> newmark =
        path == 0 ? std::make_unique<FusedStepIntegrator>(NewmarkOptions{})
                  : make_integrator(NewmarkOptions{});
    State state;
    state.u = Vector::Zero(system.n_dofs());
    state.v = Vector::Zero(system.n_dofs());
    newmark->initialize(system, state);
    integrate_steps(system, *newmark, state, 1e-3, 10, nothing);
    state.v[17] = std::numeric_limits<double>::infinity();
    try {
      integrate_steps(system, *newmark, state, 1e-3, 10, nothing);
    } catch (const NumericalError& e) {
      messages[path] = e.what();
      CHECK(e.step() == 11);
    }
    if (path == 0) CHECK(static_cast<FusedStepIntegrator&>(*newmark).n_fused_steps() == 10);
  }
  CHECK(messages[0] == "newmark: the state is no longer finite (at step 11, t = 0.011000 s)");
  CHECK(messages[0] == messages[1]);
}

TEST_CASE("fused step: each build of the first sweep (SSE2, AVX2, AVX-512) gives the same bits",
          "[fused_step]") {
  // The cases above take the widest kernel this processor runs; here each one it runs. The
  // kernel is chosen at run time by the processor, so one binary on two machines of a cluster
  // runs two kernels: for the parts of a study to merge to the bytes of one process, the kernels
  // must give the same bits (their file is compiled without FMA contraction for that).
  BeamSpec spec;
  spec.span_lengths = {25.0, 25.0};
  spec.elements_per_span = 40;
  const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
  const Vehicle truck(test::three_axle_truck(3e3));
  const Vehicle car(find_vehicle_preset("half_car")->spec);
  VehicleMotion back{22.0, 51.0};
  back.direction = Direction::backward;
  const SampledProfile road = class_a_road(-20.0, 80.0);
  const Traffic traffic({{&truck, VehicleMotion{18.0, 1.0}}, {&car, back}});
  std::vector<State> first;
  for (const SweepKernel kernel : {SweepKernel::sse2, SweepKernel::avx2, SweepKernel::avx512}) {
    if (!runs_sweep_kernel(kernel)) {
      // A build this processor does not run is refused, not taken.
      CHECK_THROWS_AS(BandBridgeSolver(bridge, kernel), PreconditionError);
      continue;
    }
    INFO("kernel " << static_cast<int>(kernel));
    CHECK(BandBridgeSolver(bridge, kernel).sweep_kernel() == kernel);
    std::vector<State> trajectory;
    CHECK(compare_crossing<NewmarkOptions>(bridge, traffic, road, 1e-3, 1500, kernel,
                                           &trajectory) == 1500);
    if (first.empty()) {
      first = std::move(trajectory);
      continue;
    }
    REQUIRE(trajectory.size() == first.size());
    long differing = 0;
    for (std::size_t k = 0; k < first.size(); ++k)
      if (!same_bits(trajectory[k].u, first[k].u) || !same_bits(trajectory[k].v, first[k].v) ||
          !same_bits(trajectory[k].a, first[k].a))
        ++differing;
    CHECK(differing == 0);
  }
  CHECK(BandBridgeSolver(bridge).sweep_kernel() == widest_sweep_kernel());
}

TEST_CASE("fused step: taken from fused_step_min_dofs bridge DOFs on, by Newmark and Wilson",
          "[fused_step]") {
  const Vehicle car(find_vehicle_preset("quarter_car")->spec);
  const SmoothRoad road;
  for (const int elements : {60, 50000}) {  // 120 and 100 000 DOFs
    BeamSpec spec;
    spec.span_lengths = {20.0};
    spec.elements_per_span = elements;
    const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
    VehicleBridgeSystem system(bridge, Traffic(car, VehicleMotion{20.0, 5.0}), road);
    INFO(bridge.n_dofs() << " bridge DOFs");
    CHECK(FusedStepIntegrator::takes_fused_steps(system));
    const bool large = bridge.n_dofs() >= fused_step_min_dofs;
    for (const IntegratorOptions& options :
         {IntegratorOptions{NewmarkOptions{}}, IntegratorOptions{WilsonOptions{}}}) {
      const std::unique_ptr<Integrator> chosen = make_large_bridge_integrator(options, system);
      CHECK((chosen != nullptr) == large);
      if (chosen) CHECK(chosen->name() == integrator_name(options));
    }
    CHECK(make_large_bridge_integrator(IdaOptions{}, system) == nullptr);
    // No fused form: the crossing takes their own passes on any bridge.
    for (const IntegratorOptions& options :
         {IntegratorOptions{GeneralizedAlphaOptions{}}, IntegratorOptions{HhtOptions{}},
          IntegratorOptions{BatheOptions{}}, IntegratorOptions{CentralDifferenceOptions{}}})
      CHECK(make_large_bridge_integrator(options, system) == nullptr);
  }
}

TEST_CASE("fused step: none with a dense inverse, CHOLMOD or another system: plain steps",
          "[fused_step]") {
  const Vehicle car(find_vehicle_preset("quarter_car")->spec);
  const SmoothRoad road;
  BeamSpec spec;
  spec.span_lengths = {20.0};
  spec.elements_per_span = 60;
  const Bridge bridge(spec, RayleighSpec{0.03, 1, 2});
  const Traffic traffic(car, VehicleMotion{20.0, 5.0});
  BridgeSolverOptions dense;
  dense.dense_inverse_limit = bridge.n_dofs();
  BridgeSolverOptions cholmod;
  cholmod.factor = BridgeSolverOptions::Factor::cholmod;
  const auto dense_solver = make_bridge_solver(bridge, dense);
  const auto cholmod_solver = make_bridge_solver(bridge, cholmod);
  VehicleBridgeSystem with_inverse(bridge, traffic, road, dense_solver.get());
  VehicleBridgeSystem with_cholmod(bridge, traffic, road, cholmod_solver.get());
  VehicleOnRoadSystem approach(traffic, road);
  MovingForceSystem force(bridge, {MovingForce{1e5, 20.0}});
  for (SecondOrderSystem* system :
       std::vector<SecondOrderSystem*>{&with_inverse, &with_cholmod, &approach, &force}) {
    CHECK_FALSE(FusedStepIntegrator::takes_fused_steps(*system));
    CHECK(make_large_bridge_integrator(NewmarkOptions{}, *system) == nullptr);
    // Stepped anyway: the plain integrator's steps, to the bit.
    FusedStepIntegrator fused{WilsonOptions{}};
    const std::unique_ptr<Integrator> plain = make_integrator(WilsonOptions{});
    State a;
    a.u = Vector::Zero(system->n_dofs());
    a.v = Vector::Zero(system->n_dofs());
    if (system == &approach) a.u.setConstant(1e-3);
    State b = a;
    fused.initialize(*system, a);
    plain->initialize(*system, b);
    for (int k = 0; k < 300; ++k) {
      fused.step(*system, 1e-3, a);
      plain->step(*system, 1e-3, b);
    }
    CHECK(fused.n_fused_steps() == 0);
    CHECK(same_bits(a.u, b.u));
    CHECK(same_bits(a.v, b.v));
    CHECK(same_bits(a.a, b.a));
    CHECK(a.u.lpNorm<Eigen::Infinity>() > 0.0);
  }
}
