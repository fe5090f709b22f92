// Work-precision of the time integrators (Wilson-θ, Newmark, generalized-α, HHT-α, Bathe, the
// central difference, IDA) on Frýba's moving-force case: 100 kN at 20 m/s over the seed bridge
// (15 m, 20 elements), ζ = 0 and ζ = 3 % Rayleigh. The implicit fixed-step schemes at their
// defaults on one Δt ladder; the central difference, stable only for Δt ≤ 2/ω_max = 27.7 µs
// here, on its own (multiples of the reference step); IDA over rtol.
//
// For every run: the maximum over the output samples of |w_fe − w_ref| / max|w_ref| at midspan,
//   * w_ref = Frýba's modal series (60 modes; validation/common/fryba_series.hpp) — the error a
//     user sees against the continuum, which includes the spatial error of the 20-element mesh;
//   * w_ref = the same mesh integrated with an overkill step (Newmark at 1/64 and 1/128 of the
//     finest Δt, Richardson-extrapolated) — the time-integration error alone;
// and the CPU time of the crossing (simulate_crossing on a prebuilt bridge: system set-up, the
// factorisation and the time loop; the reference evaluation is outside the timed region), the
// median of several repeats.
//
// Usage: work_precision_driver [OUTPUT_FOLDER]   (default out/benchmarks)
// Writes OUTPUT_FOLDER/work_precision.csv; scripts/plot_work_precision.py draws it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/fryba_series.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/parameters.hpp"

namespace ref = vbi::reference;

namespace {

constexpr double load = 1e5;            // P [N]
constexpr double speed = 20.0;          // v [m/s]
constexpr double midspan = 7.5;         // [m]
constexpr double ida_output_dt = 1e-3;  // IDA's output interval [s]
// Δt = 16 ms · 2^-k, k = 0..7: the factor-2 ladder that contains the seed's 1 ms and ends at the
// finest 0.125 ms (a ladder from 20 ms would miss both).
constexpr double coarsest_dt = 0.016;  // [s]
constexpr int n_dt = 8;
// The overkill reference: Newmark at finest/64 and finest/128, so that even the undamped highest
// FE mode (7.2e4 rad/s) is in Newmark's asymptotic range (ω Δt ≈ 0.14); every Δt above is a
// multiple of it.
constexpr double reference_dt = 0.000125 / 64;  // [s]
// The central difference at 12, 6 and 3 reference steps (23.4, 11.7, 5.9 µs): below its limit.
constexpr int central_difference_strides[] = {12, 6, 3};
// Long enough for the last sample of the coarsest Δt (47 steps of 16 ms = 0.752 s).
constexpr double reference_end = 0.77;  // [s]

vbi::Scenario make_scenario(double zeta, const std::string& integrator, double dt) {
  vbi::Config config;
  config.set("bridge.spans", "15");
  config.set("bridge.elements_per_span", "20");
  config.set("bridge.damping_ratio", vbi::format_number(zeta));
  config.set("bridge.damping_modes", "1,2");
  config.set("vehicle.model", "moving_force");
  config.set("vehicle.force", vbi::format_number(load));
  config.set("vehicle.speed", vbi::format_number(speed));
  config.set("vehicle.start", "0");
  config.set("solver.integrator", integrator);
  config.set("solver.dt", vbi::format_number(dt));
  return vbi::read_scenario(config);
}

ref::FrybaMovingForce series(double zeta) {
  const ref::SimplySupportedBeam beam{15.0, 3.5e10 * 0.5273, 28125.0};
  const auto rayleigh = ref::rayleigh_coefficients(beam, 1, zeta, 2, zeta);
  return ref::FrybaMovingForce(beam, load, speed, ref::rayleigh_damping_ratio(beam, rayleigh), 60);
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 == 1 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

struct Timed {
  vbi::CrossingResult result;
  double cpu_time = 0.0;   // median process CPU time [s]
  double wall_time = 0.0;  // median wall time [s]
  int n_repeats = 0;
};

/// Runs the crossing at least 5 times (3 if one run takes over 1 s) and until 0.3 s of CPU time
/// are spent (at most 51 times).
Timed time_crossing(const vbi::Bridge& bridge, const vbi::Scenario& s) {
  const vbi::SmoothRoad road;
  std::vector<double> cpu, wall;
  Timed t;
  double total = 0.0;
  std::size_t min_repeats = 5;
  while (cpu.size() < min_repeats || (total < 0.3 && cpu.size() < 51)) {
    const std::clock_t c0 = std::clock();
    const auto w0 = std::chrono::steady_clock::now();
    t.result = vbi::simulate_crossing(bridge, s, road);
    const auto w1 = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    cpu.push_back(static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double>(w1 - w0).count());
    total += cpu.back();
    if (cpu.size() == 1 && cpu.front() > 1.0) min_repeats = 3;
  }
  t.cpu_time = median(cpu);
  t.wall_time = median(wall);
  t.n_repeats = static_cast<int>(cpu.size());
  return t;
}

/// Midspan deflection of the same mesh on the grid k·reference_dt, k = 0 .. : Newmark at h and
/// h/2, Richardson-extrapolated (4 w_{h/2} − w_h)/3 (Newmark is second order).
struct FineReference {
  std::vector<double> w;         // [m]
  double richardson_change = 0;  // max |w_R − w_{h/2}| / max |w_R|: the h/2 run's error estimate
};

FineReference fine_reference(const vbi::Bridge& bridge, double zeta) {
  const vbi::SmoothRoad road;
  auto run = [&](double dt) {
    vbi::Scenario s = make_scenario(zeta, "newmark", dt);
    s.solver.end_time = reference_end;
    return vbi::simulate_crossing(bridge, s, road).history.column("bridge_mid_disp");
  };
  const std::vector<double> coarse = run(reference_dt);
  const std::vector<double> fine = run(reference_dt / 2);
  FineReference r;
  r.w.resize(coarse.size());
  double change = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < coarse.size(); ++k) {
    r.w[k] = (4.0 * fine[2 * k] - coarse[k]) / 3.0;
    change = std::max(change, std::abs(r.w[k] - fine[2 * k]));
    peak = std::max(peak, std::abs(r.w[k]));
  }
  r.richardson_change = change / peak;
  return r;
}

struct Errors {
  double vs_series = 0.0;  // [-]
  double vs_fine = 0.0;    // [-]
};

/// Max over the output samples of the run (sample k at t = k·dt) of the two errors.
Errors errors(const vbi::HistoryTable& h, double dt, const ref::FrybaMovingForce& f,
              const FineReference& fine) {
  const std::vector<double> t = h.column("t");
  const std::vector<double> w = h.column("bridge_mid_disp");
  const long stride = std::lround(dt / reference_dt);
  double d_series = 0, peak_series = 0, d_fine = 0, peak_fine = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double wr = f.deflection_up(midspan, t[k]);
    d_series = std::max(d_series, std::abs(w[k] - wr));
    peak_series = std::max(peak_series, std::abs(wr));
    const double wf = fine.w.at(static_cast<std::size_t>(k * stride));
    d_fine = std::max(d_fine, std::abs(w[k] - wf));
    peak_fine = std::max(peak_fine, std::abs(wf));
  }
  return {d_series / peak_series, d_fine / peak_fine};
}

std::optional<long> statistic(const vbi::CrossingResult& r, const std::string& name) {
  for (const auto& s : r.integrator_statistics)
    if (s.name == name) return s.value;
  return std::nullopt;
}

std::string optional_text(const std::optional<long>& v) { return v ? std::to_string(*v) : ""; }

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out/benchmarks";
  std::filesystem::create_directories(out);

  const std::vector<std::string> ida_counters{"ida_steps",
                                              "ida_residual_evaluations",
                                              "ida_nonlinear_iterations",
                                              "ida_error_test_failures",
                                              "ida_linear_solves",
                                              "ida_cj_changes"};
  std::ostringstream csv;
  csv << "integrator,zeta,dt_s,rtol,atol,error_rel,error_time_rel,cpu_time_s,wall_time_s,"
         "n_repeats,n_steps,n_factorizations";
  for (const auto& c : ida_counters) csv << ',' << c;
  csv << '\n';

  for (const double zeta : {0.0, 0.03}) {
    const vbi::Scenario base = make_scenario(zeta, "newmark", 1e-3);
    const vbi::Bridge bridge(base.beam, base.damping);
    const ref::FrybaMovingForce f = series(zeta);
    const FineReference fine = fine_reference(bridge, zeta);
    std::cerr << "zeta " << zeta << ": overkill reference (Newmark, dt " << reference_dt
              << " and half, Richardson) changes the half-step run by " << fine.richardson_change
              << " (relative)\n";

    struct Case {
      std::string integrator;
      double dt;
      double rtol;  // 0: not IDA
    };
    std::vector<Case> cases;
    for (const std::string integrator : {"wilson", "newmark", "generalized_alpha", "hht", "bathe"})
      for (int k = 0; k < n_dt; ++k)
        cases.push_back({integrator, coarsest_dt / std::pow(2.0, k), 0});
    for (const int stride : central_difference_strides)
      cases.push_back({"central_difference", stride * reference_dt, 0});
    for (int e = 3; e <= 10; ++e) cases.push_back({"ida", ida_output_dt, std::pow(10.0, -e)});

    for (const Case& c : cases) {
      vbi::Scenario s = make_scenario(zeta, c.integrator, c.dt);
      if (c.rtol > 0) {
        std::get<vbi::IdaOptions>(s.solver.integrator).rtol = c.rtol;
        std::get<vbi::IdaOptions>(s.solver.integrator).atol = c.rtol * 1e-4;
      }
      const Timed t = time_crossing(bridge, s);                  // timed: the crossing only
      const Errors e = errors(t.result.history, c.dt, f, fine);  // not timed
      csv << c.integrator << ',' << vbi::format_number(zeta) << ',' << vbi::format_number(c.dt)
          << ',' << (c.rtol > 0 ? vbi::format_number(c.rtol) : "") << ','
          << (c.rtol > 0 ? vbi::format_number(std::get<vbi::IdaOptions>(s.solver.integrator).atol)
                         : "")
          << ',' << vbi::format_number(e.vs_series) << ',' << vbi::format_number(e.vs_fine) << ','
          << vbi::format_number(t.cpu_time) << ',' << vbi::format_number(t.wall_time) << ','
          << t.n_repeats << ',' << t.result.n_steps << ',' << t.result.counters.n_factorizations;
      for (const auto& name : ida_counters) csv << ',' << optional_text(statistic(t.result, name));
      csv << '\n';
      std::cerr << c.integrator << " zeta " << zeta << " dt " << c.dt << " rtol " << c.rtol
                << ": error " << e.vs_series << " (time only " << e.vs_fine << "), cpu "
                << t.cpu_time * 1e3 << " ms\n";
    }
  }
  const std::string path = (out / "work_precision.csv").string();
  vbi::write_file_atomically(path, csv.str());
  std::cout << "wrote " << path << '\n';
  return 0;
}
