// Per-step cost of the coupled solve as a function of the number of wheels on the bridge
// (issue: no fixed cap on axles), against the naive baseline in the same run.
//
// Bridge: four continuous 15 m spans (60 m), 20 elements each (80 elements; the `dofs` counter
// is bridge + vehicle), Rayleigh 3 % on modes 1, 2, smooth road,
// Newmark (β = 1/4, γ = 1/2), Δt = 1 ms, 20 m/s. Vehicles: the seed quarter car (1 wheel), the
// seed half car (2), a 5-axle rigid body and a 32-axle rigid body (8 cars × 4 axles under one
// body; fixed-capacity algebra up to 11 axles, heap algebra above). Every wheel is on the bridge
// for the whole timed window (200 steps): the front axle starts 2 m past the vehicle's length.
//   fast:  VehicleBridgeSystem (bridge factorised once by CHOLMOD in the set-up; per step one
//          back-substitution with 1 + n_wheels columns and a dense LU of n_v + n_wheels).
//   naive: the same residual and products; every solve assembles the coupled matrix and
//          factorises it with Eigen::SparseLU.
// Counters: s_per_step [s], wheels, dofs.
#include <benchmark/benchmark.h>

#include <Eigen/SparseLU>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/recording/vehicle_crossing_recorder.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/time_loop.hpp"
#include "vbi/vehicle/vehicle.hpp"

namespace {

constexpr double dt = 1e-3;     // [s]
constexpr double speed = 20.0;  // [m/s]
constexpr long steps = 200;     // 4 m of travel: every wheel stays on the 60 m deck

vbi::Axle seed_axle(double offset) { return vbi::Axle{offset, 700.0, 4e5, 1e4, 1.75e6, 0.0}; }

/// A rigid body on n axles 1.3 m apart (n = 1: the seed quarter car, n = 2: the seed half car).
vbi::VehicleSpec vehicle_with(int n_axles) {
  vbi::VehicleSpec spec;
  spec.body_mass = n_axles <= 2 ? 16200.0 : 7500.0 * n_axles;
  if (n_axles == 1) {
    spec.pitch = false;
    spec.axles = {seed_axle(0.0)};
    return spec;
  }
  if (n_axles == 2) {
    spec.axles = {seed_axle(2.75), seed_axle(-2.75)};
    return spec;
  }
  const double length = 1.3 * (n_axles - 1);
  for (int i = 0; i < n_axles; ++i) spec.axles.push_back(seed_axle(length / 2 - 1.3 * i));
  spec.body_pitch_inertia = spec.body_mass * length * length / 12.0;
  return spec;
}

vbi::BeamSpec four_spans() {
  vbi::BeamSpec spec;
  spec.span_lengths.assign(4, 15.0);
  spec.elements_per_span = 20;
  return spec;
}

class NaiveSystem final : public vbi::SecondOrderSystem {
 public:
  explicit NaiveSystem(vbi::VehicleBridgeSystem& system) : system_(system) {}
  vbi::Index n_dofs() const override { return system_.n_dofs(); }
  void residual(double t, vbi::ConstVectorRef u, vbi::ConstVectorRef v, vbi::ConstVectorRef a,
                vbi::VectorRef r) override {
    system_.residual(t, u, v, a, r);
  }
  void apply(const vbi::EffectiveCoefficients& c, double t, vbi::ConstVectorRef x,
             vbi::VectorRef y) override {
    system_.apply(c, t, x, y);
  }
  void solve(const vbi::EffectiveCoefficients& c, double t, vbi::ConstVectorRef b,
             vbi::VectorRef x) override {
    Eigen::SparseLU<vbi::SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
    lu.compute(system_.assemble_effective_matrix(c, t));
    if (lu.info() != Eigen::Success) throw std::runtime_error("naive baseline: SparseLU failed");
    x = lu.solve(b);
  }

 private:
  vbi::VehicleBridgeSystem& system_;
};

class RowSink final : public vbi::Observer {
 public:
  explicit RowSink(const vbi::VehicleBridgeSystem& system)
      : rows_(system), row_(rows_.probes().size()) {}
  void observe(const vbi::State& state) override {
    rows_.write_row(state, row_.data());
    benchmark::DoNotOptimize(row_.data());
  }

 private:
  vbi::VehicleCrossingRecorder rows_;
  std::vector<double> row_;
};

struct Crossing {
  explicit Crossing(int n_axles)
      : bridge(four_spans(), vbi::RayleighSpec{0.03, 1, 2}),
        vehicle(vehicle_with(n_axles)),
        system(bridge, vehicle, road, vbi::VehicleMotion{speed, vehicle.length() + 2.0}),
        naive(system) {
    vbi::Newmark newmark;  // the one CHOLMOD factorisation belongs to the set-up
    RowSink sink(system);
    vbi::State state = rest_state();
    vbi::integrate(system, newmark, state, dt, 1, sink);
  }
  vbi::State rest_state() const {
    vbi::State s;
    s.u = vbi::Vector::Zero(system.n_dofs());
    s.v = vbi::Vector::Zero(system.n_dofs());
    return s;
  }
  vbi::Bridge bridge;
  vbi::Vehicle vehicle;
  vbi::SmoothRoad road;
  vbi::VehicleBridgeSystem system;
  NaiveSystem naive;
};

void time_loop(benchmark::State& bm, Crossing& c, bool naive) {
  vbi::SecondOrderSystem& system = naive ? static_cast<vbi::SecondOrderSystem&>(c.naive) : c.system;
  vbi::Newmark newmark;
  RowSink sink(c.system);
  vbi::State state = c.rest_state();
  for (auto _ : bm) {
    state.t = 0.0;
    state.step = 0;
    state.u.setZero();
    state.v.setZero();
    vbi::integrate(system, newmark, state, dt, steps, sink);
    benchmark::DoNotOptimize(state.u.data());
  }
  bm.counters["wheels"] = c.vehicle.n_axles();
  bm.counters["dofs"] = static_cast<double>(c.system.n_dofs());
  bm.counters["s_per_step"] = benchmark::Counter(
      static_cast<double>(steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::vector<std::unique_ptr<Crossing>> crossings;
  for (const int n : {1, 2, 5, 32}) crossings.push_back(std::make_unique<Crossing>(n));
  for (const bool naive : {false, true})
    for (auto& c : crossings) {
      Crossing* crossing = c.get();
      const std::string name = std::string(naive ? "wheels_naive" : "wheels_fast") +
                               "/wheels:" + std::to_string(crossing->vehicle.n_axles());
      benchmark::RegisterBenchmark(name.c_str(), [crossing, naive](benchmark::State& bm) {
        time_loop(bm, *crossing, naive);
      })->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
