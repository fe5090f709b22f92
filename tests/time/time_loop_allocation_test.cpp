// "The time loop allocates nothing" and "the bridge is factorised once per run", checked: global
// operator new is counted while an integrator steps a coupled half-car / bridge system, and while
// a recorder writes its rows.
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "../support/vehicles.hpp"
#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/recording/moving_force_recorder.hpp"
#include "vbi/recording/vehicle_crossing_recorder.hpp"
#include "vbi/time/bathe.hpp"
#include "vbi/time/central_difference.hpp"
#include "vbi/time/generalized_alpha.hpp"
#include "vbi/time/hht_alpha.hpp"
#include "vbi/time/ida.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"

namespace {
std::atomic<long> allocations{0};
}

// Replacing the global allocation functions counts every operator new in this test binary. Every
// form is replaced (scalar and array, sized, nothrow), so that each new meets its own delete:
// replacing only some makes AddressSanitizer report alloc-dealloc mismatches at exit.
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace vbi;

namespace {

/// Steps `n` times after `warm_up` steps and returns the operator-new calls made while stepping.
long allocations_while_stepping(SecondOrderSystem& system, Integrator& integrator, int warm_up,
                                int n, double dt) {
  State s;
  s.u = Vector::Zero(system.n_dofs());
  s.v = Vector::Zero(system.n_dofs());
  integrator.initialize(system, s);
  for (int i = 0; i < warm_up; ++i) integrator.step(system, dt, s);
  const long before = allocations.load();
  for (int i = 0; i < n; ++i) integrator.step(system, dt, s);
  return allocations.load() - before;
}

/// The same, with `rows` writing one row after each step.
long allocations_while_recording(SecondOrderSystem& system, Integrator& integrator,
                                 CrossingRecorder& rows, int warm_up, int n, double dt) {
  State s;
  s.u = Vector::Zero(system.n_dofs());
  s.v = Vector::Zero(system.n_dofs());
  std::vector<double> row(rows.probes().size());
  integrator.initialize(system, s);
  for (int i = 0; i < warm_up; ++i) {
    integrator.step(system, dt, s);
    rows.write_row(s, row.data());
  }
  const long before = allocations.load();
  for (int i = 0; i < n; ++i) {
    integrator.step(system, dt, s);
    rows.write_row(s, row.data());
  }
  return allocations.load() - before;
}

VehicleSpec half_car() {
  VehicleSpec spec;
  spec.axles = {{2.75, 700, 4e5, 1e4, 1.75e6, 2e3}, {-2.75, 700, 4e5, 1e4, 1.75e6, 2e3}};
  return spec;
}

}  // namespace

TEST_CASE("the time loop allocates nothing and factorises the bridge once", "[time]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const Vehicle vehicle(half_car());
  const SmoothRoad road;
  SECTION("Wilson-theta, half car, across the bridge") {
    VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -2.0});
    WilsonTheta wilson;
    // Warm-up covers the first entry of each axle (a new number of right-hand sides).
    CHECK(allocations_while_stepping(system, wilson, 450, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION("Newmark, half car, a bridge solved by band LDLT solves (120 DOFs)") {
    BeamSpec spec;
    spec.elements_per_span = 60;
    const Bridge fine(spec, RayleighSpec{});
    VehicleBridgeSystem system(fine, vehicle, road, VehicleMotion{20.0, -2.0});
    Newmark newmark;
    CHECK(allocations_while_stepping(system, newmark, 450, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION("Newmark, half car, the same bridge on CHOLMOD's triangular solves (general storage)") {
    BeamSpec spec;
    spec.elements_per_span = 60;
    const Bridge fine(spec, RayleighSpec{});
    BridgeSolverOptions cholmod;
    cholmod.factor = BridgeSolverOptions::Factor::cholmod;
    const auto general = make_bridge_solver(fine, cholmod);
    VehicleBridgeSystem system(fine, vehicle, road, VehicleMotion{20.0, -2.0}, general.get());
    Newmark newmark;
    CHECK(allocations_while_stepping(system, newmark, 450, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION("Newmark, half car, a speed profile v(x) (slowing on the bridge)") {
    const auto profile = std::make_shared<const SpeedProfile>(std::vector<double>{0.0, 7.0, 15.0},
                                                              std::vector<double>{22.0, 18.0, 15.0});
    VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{22.0, -2.0, 0.0, profile});
    Newmark newmark;
    CHECK(allocations_while_stepping(system, newmark, 450, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION("Newmark, half car") {
    VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -2.0});
    Newmark newmark;
    CHECK(allocations_while_stepping(system, newmark, 450, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION("Newmark, a 32-axle rigid train (the heap storage of the dense algebra)") {
    // Up to 12 of its wheels are on the 15 m deck at once; the warm-up (24 m) sees every count.
    const Vehicle train(test::rigid_train(32, 2e3));
    VehicleBridgeSystem system(bridge, train, road, VehicleMotion{20.0, -2.0});
    Newmark newmark;
    CHECK(allocations_while_stepping(system, newmark, 1300, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION("generalized-alpha and HHT-alpha, half car") {
    for (const bool hht : {false, true}) {
      VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -2.0});
      GeneralizedAlpha alpha(hht ? hht_parameters(-0.1) : chung_hulbert_parameters(0.8));
      CHECK(allocations_while_stepping(system, alpha, 450, 500, 1e-3) == 0);
      CHECK(system.counters().n_factorizations == 1);
    }
  }
  SECTION("Bathe, half car: its two matrices factorised once each, on the band and on CHOLMOD") {
    BeamSpec spec;
    spec.elements_per_span = 60;
    const Bridge fine(spec, RayleighSpec{});
    for (const auto factor : {BridgeSolverOptions::Factor::automatic,
                              BridgeSolverOptions::Factor::band,
                              BridgeSolverOptions::Factor::cholmod}) {
      for (const Bridge* b : {&bridge, &fine}) {
        BridgeSolverOptions options;
        options.factor = factor;
        const auto solver = make_bridge_solver(*b, options);
        VehicleBridgeSystem system(*b, vehicle, road, VehicleMotion{20.0, -2.0}, solver.get());
        BatheComposite bathe;
        CHECK(allocations_while_stepping(system, bathe, 450, 500, 1e-3) == 0);
        CHECK(system.counters().n_factorizations == 2);
      }
    }
  }
  SECTION("Bathe, moving force") {
    MovingForceSystem system(bridge, MovingForce{1e5, 20.0, 0.0});
    BatheComposite bathe;
    CHECK(allocations_while_stepping(system, bathe, 50, 500, 1e-3) == 0);
    CHECK(system.counters().n_factorizations == 2);
  }
  SECTION("central difference, half car, within its stability limit") {
    // From 0.1 m before the bridge: both axles (5.5 m apart) enter in the warm-up.
    VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -0.1});
    CentralDifference central;
    const double dt = 0.9 * CentralDifference::max_stable_step(system.highest_circular_frequency());
    REQUIRE(12000 * dt * 20.0 > 5.6);
    CHECK(allocations_while_stepping(system, central, 12000, 2000, dt) == 0);
    CHECK(system.counters().n_factorizations == 1);
  }
  SECTION(
      "IDA, moving force: no allocation by vbi's callbacks; refactorised only when cj changes") {
    MovingForceSystem system(bridge, MovingForce{1e5, 20.0, 0.0});
    Ida ida;
    // SUNDIALS allocates with malloc (not counted); vbi's residual and linear solve must not.
    CHECK(allocations_while_stepping(system, ida, 50, 200, 1e-3) == 0);
    long cj_changes = 0;
    for (const auto& s : ida.statistics())
      if (s.name == "ida_cj_changes") cj_changes = s.value;
    CHECK(system.counters().n_factorizations <= cj_changes);
    CHECK(system.counters().n_factorizations >= 1);
  }
}

TEST_CASE("writing the rows allocates nothing, deck sensors and static response included",
          "[time][recording]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const Vehicle vehicle(half_car());
  const SmoothRoad road;
  SensorLayout sensors;
  sensors.sensors = {{"mid", 7.5}, {"off_node", 4.1}};
  sensors.under_wheels = true;
  sensors.static_response = true;
  SECTION("a half car: every vehicle, bridge and deck column") {
    VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -2.0});
    VehicleCrossingRecorder rows(system, sensors);
    REQUIRE(rows.probes().size() > 40);
    Newmark newmark;
    CHECK(allocations_while_recording(system, newmark, rows, 450, 500, 1e-3) == 0);
  }
  SECTION("two moving forces") {
    MovingForceSystem system(bridge, {MovingForce{1e5, 20.0, 0.0}, MovingForce{6e4, 25.0, -3.0}});
    MovingForceRecorder rows(system, sensors);
    Newmark newmark;
    CHECK(allocations_while_recording(system, newmark, rows, 50, 500, 1e-3) == 0);
  }
}
