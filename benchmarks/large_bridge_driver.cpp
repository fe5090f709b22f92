// Large bridges (issue 15): peak memory per DOF and CPU time per step of the seed quarter car on
// continuous 15 m spans of 500 elements (1 000 spans = 10^6 DOFs), beside a fused-loop
// estimate: the bytes one step must stream (the bands of M and K, the factor twice per solve,
// the solve's columns and the state) over the bandwidth of a triad measured in the same run.
//   build/release/large_bridge_driver [spans=1000] [steps=20] [general]
// (Newmark as the crossing chooses it, make_large_bridge_integrator: the fused step from 10^5
// bridge DOFs on; general: Newmark's own passes at any size, for a same-run baseline)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/large_bridge/large_bridge_integrator.hpp"
#include "vbi/linalg/band.hpp"
#include "vbi/recording/vehicle_crossing_recorder.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/time_loop.hpp"
#include "vbi/vehicle/vehicle.hpp"

namespace {

constexpr double dt = 1e-3;     // [s]
constexpr double speed = 20.0;  // [m/s]

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1024.0 * static_cast<double>(usage.ru_maxrss);
}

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

/// Writes each output row into one reused buffer, as the history recorder does.
class RowSink final : public vbi::Observer {
 public:
  explicit RowSink(const vbi::VehicleBridgeSystem& system)
      : rows_(system), row_(rows_.probes().size()) {}
  void observe(const vbi::State& state) override { rows_.write_row(state, row_.data()); }
  double first() const { return row_.front(); }

 private:
  vbi::VehicleCrossingRecorder rows_;
  std::vector<double> row_;
};

/// Sustained bandwidth [B/s] of a = b + s c over vectors of n doubles (24 bytes an entry).
double triad_bandwidth(long n) {
  vbi::Vector a = vbi::Vector::Zero(n), b = vbi::Vector::Ones(n), c = vbi::Vector::Ones(n);
  const double t0 = cpu_seconds();
  const int repeats = 20;
  for (int r = 0; r < repeats; ++r) a.noalias() = b + 0.5 * c, b[r] += a[n - 1 - r];
  return 24.0 * static_cast<double>(n) * repeats / (cpu_seconds() - t0);
}

}  // namespace

int main(int argc, char** argv) {
  const int n_spans = argc > 1 ? std::atoi(argv[1]) : 1000;
  const long steps = argc > 2 ? std::atol(argv[2]) : 20;
  // "general": the integrator's own passes instead of the fused step (the same states to
  // rounding).
  const bool general = argc > 3 && std::string(argv[3]) == "general";
  const double t0 = cpu_seconds();
  const vbi::Bridge bridge(beam(n_spans, 500), vbi::RayleighSpec{0.03, 1, 2});
  const double t_bridge = cpu_seconds();
  const double rss_bridge = peak_rss_bytes();  // the peak of the assembly and modal phase
  const vbi::Vehicle vehicle(seed_quarter_car());
  const vbi::SmoothRoad road;
  vbi::VehicleBridgeSystem system(bridge, vehicle, road, vbi::VehicleMotion{speed, 0.0});
  std::unique_ptr<vbi::Integrator> chosen =
      general ? nullptr : vbi::make_large_bridge_integrator(vbi::NewmarkOptions{}, system);
  const bool fused = chosen != nullptr;
  if (!chosen) chosen = std::make_unique<vbi::Newmark>();
  vbi::Integrator& newmark = *chosen;
  RowSink sink(system);
  vbi::State state;
  state.u = vbi::Vector::Zero(system.n_dofs());
  state.v = vbi::Vector::Zero(system.n_dofs());
  vbi::integrate(system, newmark, state, dt, 1, sink);  // the factorisation
  const double t_setup = cpu_seconds();
  // The peak after a whole step (the time loop allocates nothing), before the triads' vectors.
  const double rss = peak_rss_bytes();
  const double n = static_cast<double>(bridge.n_dofs());

  // Bytes a fused step must stream, for the band storage of the bridge operator
  // (coupling/band_bridge_solver.hpp; half-bandwidth b = 3, b + 1 doubles a DOF a band): the upper
  // bands of M and K once; the LDLᵀ factor once a sweep, forward and backward, with the two
  // columns of the seed quarter car's solve (the load and its one wheel) side by side; those two
  // columns written by the forward sweep and read back by the backward one (and the reverse); the
  // state u, v, a read and written once. Predictors, residual and work vectors are taken to stay
  // in cache — the ideal of one fused loop. (The fused step reads the state twice: its corrector
  // needs the finished solve. That floor is 264 B a DOF; the estimate does not allow for it.)
  const double band = static_cast<double>(bridge.beam().mass_band().b() + 1) * 8.0;
  const double bytes = n * (2.0 * band + 2.0 * band + 2.0 * 2.0 * 2.0 * 8.0 + 6.0 * 8.0);

  // The steps in five batches, each after a triad of its own: a neighbour's load on a shared
  // machine then slows a batch and its triad alike, and the median of the batches' ratios is the
  // figure (the mean step over all batches is printed beside it).
  constexpr int batches = 5;
  const long per_batch = std::max(1L, steps / batches);
  std::vector<double> ratios, triads, step_times;
  double loop_seconds = 0.0;
  for (int k = 0; k < batches; ++k) {
    const double bandwidth = triad_bandwidth(static_cast<long>(4 * n));
    const double b0 = cpu_seconds();
    vbi::integrate_steps(system, newmark, state, dt, per_batch, sink);
    const double per_step = (cpu_seconds() - b0) / static_cast<double>(per_batch);
    loop_seconds += cpu_seconds() - b0;
    triads.push_back(bandwidth);
    step_times.push_back(per_step);
    ratios.push_back(per_step / (bytes / bandwidth));
  }
  const auto median = [](std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x[x.size() / 2];
  };
  std::printf("dofs %.0f\nbridge set-up (assembly, modes) %.3f s CPU\n", n, t_bridge - t0);
  std::printf("system set-up and factorisation %.3f s CPU\n", t_setup - t_bridge);
  std::printf(
      "peak RSS %.1f MiB = %.0f B per DOF (%.0f B per DOF by the end of the bridge set-up)\n",
      rss / 1048576.0, rss / n, rss_bridge / n);
  std::printf("%s step: per step %.3f ms CPU (mean of %ld; batches", fused ? "fused" : "general",
              1e3 * loop_seconds / static_cast<double>(batches * per_batch), batches * per_batch);
  for (const double t : step_times) std::printf(" %.3f", 1e3 * t);
  std::printf(" ms)\n");
  const double triad = median(triads);
  std::printf(
      "triad bandwidth %.2f GB/s (median of %d); fused-loop estimate %.0f B = %.3f ms; ratio "
      "%.2f (median of the batches' ratios)\n",
      triad / 1e9, batches, bytes, 1e3 * bytes / triad, median(ratios));
  return 0;
}
