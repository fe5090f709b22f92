// Measured orders of convergence of the coupled FE solution: quarter car T1 (docs/theory.md §1.2)
// on the seed bridge, smooth road, 20 m/s, front axle at the left support at t = 0, to the exit.
// Error measure: max_t |q − q_ref| / max_t |q_ref| over the crossing (every sample of the coarser
// run), q = midspan deflection w(L/2) or body acceleration y_s''.
//
// 1. Time step (Wilson θ = 1.420815, Newmark average acceleration; 20 elements). Reference: the
//    SAME FE model at Δt_fine = 1 ms/256 (isolates the time error from the spatial and modal ones;
//    its own error is ≈ 1/256² of the 1 ms one). Δt = 1, 0.5, 0.25, 0.125 ms; order of each
//    halving p = log2(e(Δt)/e(Δt/2)). Expected 2 (both schemes are second order, docs/theory.md
//    §4).
//    * ζ = 3 % Rayleigh (modes 1, 2): p ≥ 1.95 for w and y_s'' (measured 1.99–2.00).
//    * ζ = 0: y_s'' p ≥ 1.85 (measured 1.87–2.05). w is pre-asymptotic: the undamped FE modes far
//      above the time resolution (ω_max ≈ 4e4 rad/s for 20 elements, ω_max Δt ≫ 1) ring with
//      phase errors, and the deflection error falls only as ≈ Δt^1.2–1.7 per halving (overall
//      order 1 ms → 0.125 ms measured 1.33 Wilson, 1.54 Newmark; checked: falls at every halving
//      and overall order ≥ 1.2). Stiffness-proportional Rayleigh damping removes those modes.
// 2. Mesh (10, 20, 40, 80 elements, Richardson-style against 160 elements; Newmark, Δt = 0.25 ms
//    — the time error is the same on every mesh and cancels: the differences are identical at
//    0.125 ms; ζ = 3 %). Expected for Hermite cubics: nodal displacements exact for static point
//    loads, dynamic error dominated by the frequency error O(h⁴) — so w = O(h⁴). But the deflection
//    UNDER THE WHEEL, N(x)·u, is the element's cubic interpolation of a solution whose third
//    derivative jumps at the wheel: it misses the clamped-element term P s³(a − s)³/(3 EJ a³), an
//    O(h³) error (mean 1/140 of P a³/(3EJ)), and the vehicle feels it: y_s'' = O(h³).
//    * y_s'': order of each refinement ≥ 2.9 (measured 3.53, 3.22, 3.26; against 640 elements the
//    last
//      is 3.11: → 3); least-squares order 3 ± 0.35 (measured 3.33).
//    * w: least-squares order over 10–80 elements ≥ 3.4 (measured 3.60;
//    refinements 3.92, 1.88, 5.56:
//      at 40 elements the element-passing frequency v/a = 53.3 Hz nearly resonates with f_3 =
//      50.9 Hz, which is visible at midspan — the same pattern for a moving constant force, and the
//      40-element error is 2–4× smaller at 12–28 m/s other than 20; README).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;

namespace {

struct History {
  std::vector<double> deflection, body;
};

History run(const std::string& integrator, double dt, int elements, double zeta) {
  Config config =
      Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/convergence/config.ini", {});
  config.set("solver.integrator", integrator);
  config.set("solver.dt", format_number(dt));
  config.set("bridge.elements_per_span", std::to_string(elements));
  config.set("bridge.damping_ratio", format_number(zeta));
  const Scenario s = read_scenario(config);
  const Bridge bridge(s.beam, s.damping);
  const CrossingResult r = simulate_crossing(bridge, s, SmoothRoad());
  return {r.history.column("bridge_mid_disp"), r.history.column("body_acc")};
}

/// max |a − b| / max |b| with b sampled every `stride`-th value (b is the finer run).
double relative_error(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE((b.size() - 1) % (a.size() - 1) == 0);
  const std::size_t stride = (b.size() - 1) / (a.size() - 1);
  double d = 0, p = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i * stride]));
    p = std::max(p, std::abs(b[i * stride]));
  }
  return d / p;
}

/// Least-squares slope of log e against log(1/h) (h halves from one entry to the next).
double fitted_order(const std::vector<double>& errors) {
  const double n = static_cast<double>(errors.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double x = static_cast<double>(k) * std::log(2.0), y = -std::log(errors[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST_CASE("convergence: order in dt, quarter car, Wilson and Newmark", "[validation]") {
  const std::vector<double> steps{1e-3, 5e-4, 2.5e-4, 1.25e-4};
  for (const double zeta : {0.03, 0.0})
    for (const std::string integrator : {"wilson", "newmark"}) {
      const History fine = run(integrator, 1e-3 / 256, 20, zeta);
      std::vector<double> ew, eb;
      for (const double dt : steps) {
        const History h = run(integrator, dt, 20, zeta);
        ew.push_back(relative_error(h.deflection, fine.deflection));
        eb.push_back(relative_error(h.body, fine.body));
      }
      for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        const double pw = std::log2(ew[k] / ew[k + 1]), pb = std::log2(eb[k] / eb[k + 1]);
        INFO(integrator << " zeta " << zeta << " dt " << steps[k] << " -> " << steps[k + 1]
                        << ": w " << ew[k] << " -> " << ew[k + 1] << " (order " << pw << "), y_s'' "
                        << eb[k] << " -> " << eb[k + 1] << " (order " << pb << ")");
        if (zeta > 0) {
          CHECK(pw >= 1.95);
          CHECK(pb >= 1.95);
        } else {
          CHECK(pb >= 1.85);
          CHECK(ew[k + 1] < ew[k]);
        }
      }
      const double overall =
          std::log2(ew.front() / ew.back()) / static_cast<double>(steps.size() - 1);
      INFO(integrator << " zeta " << zeta << ": overall order of w " << overall);
      CHECK(overall >= (zeta > 0 ? 1.95 : 1.2));
    }
}

TEST_CASE("convergence: order in the number of elements, quarter car", "[validation]") {
  const std::vector<int> meshes{10, 20, 40, 80};
  const History finest = run("newmark", 2.5e-4, 160, 0.03);
  std::vector<double> ew, eb;
  for (const int n : meshes) {
    const History h = run("newmark", 2.5e-4, n, 0.03);
    ew.push_back(relative_error(h.deflection, finest.deflection));
    eb.push_back(relative_error(h.body, finest.body));
  }
  for (std::size_t k = 0; k + 1 < meshes.size(); ++k) {
    const double pw = std::log2(ew[k] / ew[k + 1]), pb = std::log2(eb[k] / eb[k + 1]);
    INFO(meshes[k] << " -> " << meshes[k + 1] << " elements: w " << ew[k] << " -> " << ew[k + 1]
                   << " (order " << pw << "), y_s'' " << eb[k] << " -> " << eb[k + 1] << " (order "
                   << pb << ")");
    CHECK(pb >= 2.9);
    CHECK(ew[k + 1] < ew[k]);
  }
  const double order_w = fitted_order(ew), order_b = fitted_order(eb);
  INFO("least-squares orders over 10-80 elements: w " << order_w << ", y_s'' " << order_b);
  CHECK(order_w >= 3.4);
  CHECK(order_b == Approx(3.0).margin(0.35));
}
