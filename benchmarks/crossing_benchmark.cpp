// The time loop of a quarter-car crossing (issue: vehicle–bridge coupling), against a naive
// baseline measured in the same run.
//
//   fast  = VehicleBridgeSystem as shipped: the bridge block factorised once by CHOLMOD (set-up,
//           outside the timed region), each step one multi-column back-substitution plus a small
//           dense Schur-complement solve.
//   naive = the same residual and products, but every solve assembles the full coupled effective
//           matrix (assemble_effective_matrix) and factorises it with Eigen::SparseLU (COLAMD
//           ordering, symbolic + numeric) — what a code without the block elimination does.
//
// Seed quarter car (16.2 t body, one 700 kg axle, k_s 4e5 N/m, c_s 1e4 N s/m, k_t 1.75e6 N/m),
// 20 m/s, front axle at x = 0 at t = 0, smooth road, Newmark (β = 1/4, γ = 1/2), Δt = 1 ms,
// Rayleigh ζ = 3 % on modes 1, 2.
//   seed_crossing_*:  the seed bridge (15 m, 20 elements, 40 DOFs), the whole crossing (750 steps).
//   window_*:         bridges of ≈ 40, 10^3, 10^4, 10^5 DOFs (continuous 15 m spans of 500
//                     elements for the large ones), the first 50 steps (axle on the first span):
//                     enough for a per-step figure at every size in a few minutes.
// Each iteration re-initialises the state and integrates; the system and the integrator are built
// once. Counters: s_per_step (time per step [s]), dofs, factorizations_per_iteration.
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
constexpr long window_steps = 50;

vbi::VehicleSpec seed_quarter_car() {
  vbi::VehicleSpec spec;
  spec.body_mass = 16200.0;
  spec.pitch = false;
  spec.axles = {vbi::Axle{0.0, 700.0, 4e5, 1e4, 1.75e6, 0.0}};
  return spec;
}

vbi::BeamSpec beam(int n_spans, int elements_per_span) {
  vbi::BeamSpec spec;
  spec.span_lengths.assign(static_cast<std::size_t>(n_spans), 15.0);
  spec.elements_per_span = elements_per_span;
  return spec;
}

/// The naive baseline: residual and products from the real system, the solve by assembling and
/// LU-factorising the whole coupled matrix every time.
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
    const vbi::SparseMatrix a = system_.assemble_effective_matrix(c, t);
    Eigen::SparseLU<vbi::SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
    lu.compute(a);
    if (lu.info() != Eigen::Success) throw std::runtime_error("naive baseline: SparseLU failed");
    x = lu.solve(b);
    ++n_factorizations_;
  }
  long n_factorizations() const { return n_factorizations_; }

 private:
  vbi::VehicleBridgeSystem& system_;
  long n_factorizations_ = 0;
};

/// Writes each output row into one reused buffer, as the history recorder does (no allocation).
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

/// Everything one crossing needs, built once (set-up: assembly, modes, Rayleigh C).
struct Crossing {
  Crossing(int n_spans, int elements_per_span)
      : bridge(beam(n_spans, elements_per_span), vbi::RayleighSpec{0.03, 1, 2}),
        vehicle(seed_quarter_car()),
        system(bridge, vehicle, road, vbi::VehicleMotion{speed, 0.0}),
        naive(system) {
    // The one CHOLMOD factorisation of the run belongs to the set-up: one step makes it.
    vbi::Newmark newmark;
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

long factorizations(const Crossing& c, bool naive) {
  return naive ? c.naive.n_factorizations() : c.system.counters().n_factorizations;
}

void time_loop(benchmark::State& bm, Crossing& c, bool naive, long n_steps) {
  vbi::SecondOrderSystem& system = naive ? static_cast<vbi::SecondOrderSystem&>(c.naive) : c.system;
  vbi::Newmark newmark;
  RowSink sink(c.system);
  vbi::State state = c.rest_state();
  const long factorizations_before = factorizations(c, naive);
  for (auto _ : bm) {
    state.t = 0.0;
    state.step = 0;
    state.u.setZero();
    state.v.setZero();
    vbi::integrate(system, newmark, state, dt, n_steps, sink);
    benchmark::DoNotOptimize(state.u.data());
  }
  bm.counters["dofs"] = static_cast<double>(c.system.n_dofs());
  bm.counters["steps"] = static_cast<double>(n_steps);
  bm.counters["s_per_step"] = benchmark::Counter(
      static_cast<double>(n_steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bm.counters["factorizations_per_iteration"] =
      benchmark::Counter(static_cast<double>(factorizations(c, naive) - factorizations_before),
                         benchmark::Counter::kAvgIterations);
  bm.SetLabel(naive ? "naive SparseLU every step" : "once-factorised CHOLMOD + Schur");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // (spans, elements per span): 40, 1 000, 9 991, 99 901 bridge DOFs (+ 2 vehicle DOFs).
  const std::vector<std::pair<int, int>> sizes{{1, 20}, {1, 500}, {10, 500}, {100, 500}};
  std::vector<std::unique_ptr<Crossing>> crossings;
  for (const auto& [spans, elements] : sizes)
    crossings.push_back(std::make_unique<Crossing>(spans, elements));
  Crossing& seed = *crossings.front();
  const long seed_steps = 750;  // 15 m at 20 m/s in steps of 1 ms (751 states with t = 0)

  for (const bool naive : {false, true}) {
    const std::string kind = naive ? "naive" : "fast";
    benchmark::RegisterBenchmark(("seed_crossing_" + kind).c_str(),
                                 [&seed, naive, seed_steps](benchmark::State& bm) {
                                   time_loop(bm, seed, naive, seed_steps);
                                 })
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
    for (auto& c : crossings) {
      Crossing* crossing = c.get();
      const std::string name =
          "window_" + kind + "/dofs:" + std::to_string(crossing->system.n_dofs());
      benchmark::RegisterBenchmark(name.c_str(),
                                   [crossing, naive](benchmark::State& bm) {
                                     time_loop(bm, *crossing, naive, window_steps);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
