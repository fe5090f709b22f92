// Moving constant force on the seed bridge against Frýba's modal series (docs/theory.md §3.1),
// computed independently in validation/common/fryba_series.hpp from the formulas, 60 modes
// (truncation < 3e-15 m/N). Cases of issue "time integration":
//   * max midspan deflection within 0.3 % (ζ = 0) and 0.05 % (ζ = 3 % Rayleigh) at Δt = 1 ms,
//     time of the maximum within 1 ms — Wilson-θ, Newmark, IDA;
//   * measured order of convergence in Δt of the midspan deflection ≥ 1.95 (Wilson, Newmark);
//     IDA's error falls as rtol falls;
//   * free vibration after the load leaves: amplitude against the series / Frýba's formula;
//   * generalized-α, HHT-α, Bathe and the central difference: the same maximum and order checks.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "common/fryba_series.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/time/time_loop.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

Scenario case_scenario(double zeta, const std::string& integrator, double dt) {
  Config config =
      Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/moving_force/config.ini", {});
  config.set("bridge.damping_ratio", std::to_string(zeta));
  config.set("solver.integrator", integrator);
  config.set("solver.dt", format_number(dt));
  return read_scenario(config);
}

ref::FrybaMovingForce series(const Bridge& bridge, double zeta) {
  const ref::SimplySupportedBeam beam{15.0, 3.5e10 * 0.5273, 28125.0};
  // Rayleigh damping fitted on the EXACT ω1, ω2 (the FE fits its own; they differ by < 1e-5).
  (void)bridge;
  const auto rayleigh = ref::rayleigh_coefficients(beam, 1, zeta, 2, zeta);
  return ref::FrybaMovingForce(beam, 1e5, 20.0, ref::rayleigh_damping_ratio(beam, rayleigh), 60);
}

struct Comparison {
  double max_fe, max_ref;      // max upward-positive deflection magnitude [m] (downward peak)
  double t_max_fe, t_max_ref;  // [s]
  double max_error_relative;   // max_t |w_fe − w_ref| / max |w_ref| over the samples
};

Comparison compare(const CrossingResult& r, const ref::FrybaMovingForce& f) {
  const auto t = r.history.column("t");
  const auto w = r.history.column("bridge_mid_disp");
  Comparison c{0, 0, 0, 0, 0};
  double max_diff = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double wr = f.deflection_up(7.5, t[i]);
    max_diff = std::max(max_diff, std::abs(w[i] - wr));
    if (-w[i] > c.max_fe) c.max_fe = -w[i], c.t_max_fe = t[i];
    if (-wr > c.max_ref) c.max_ref = -wr;
  }
  // Time of the reference maximum on a 0.1 ms grid.
  double best = 0;
  for (double tt = 0; tt <= f.crossing_time(); tt += 1e-4)
    if (f.deflection_down(7.5, tt) > best) best = f.deflection_down(7.5, tt), c.t_max_ref = tt;
  c.max_error_relative = max_diff / c.max_ref;
  return c;
}

}  // namespace

TEST_CASE("moving force: maximum midspan deflection at dt = 1 ms, all integrators",
          "[validation]") {
  for (const std::string integrator : {"wilson", "newmark", "ida"}) {
    for (const double zeta : {0.0, 0.03}) {
      const Scenario s = case_scenario(zeta, integrator, 1e-3);
      const Bridge bridge(s.beam, s.damping);
      const CrossingResult r = simulate_crossing(bridge, s, SmoothRoad());
      const Comparison c = compare(r, series(bridge, zeta));
      const double tolerance = zeta == 0.0 ? 3e-3 : 5e-4;  // issue / docs/theory.md §8.3
      INFO(integrator << " zeta " << zeta << ": max FE " << c.max_fe << " ref " << c.max_ref
                      << " t " << c.t_max_fe << " vs " << c.t_max_ref);
      CHECK(std::abs(c.max_fe - c.max_ref) / c.max_ref < tolerance);
      CHECK(std::abs(c.t_max_fe - c.t_max_ref) <= 1e-3 + 1e-9);
      CHECK(r.counters.n_factorizations == (integrator == "ida" ? r.counters.n_factorizations : 1));
    }
  }
}

TEST_CASE("moving force: reference maximum is the docs/theory.md table value", "[validation]") {
  // The series itself against §3.1 (P = 1 N there): 4.166031e-9 and 4.042333e-9 m/N.
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  double m0 = 0, m3 = 0;
  const auto f0 = series(bridge, 0.0), f3 = series(bridge, 0.03);
  for (double t = 0; t <= 0.75; t += 1e-4) {
    m0 = std::max(m0, f0.deflection_down(7.5, t) / 1e5);
    m3 = std::max(m3, f3.deflection_down(7.5, t) / 1e5);
  }
  CHECK(m0 == Approx(4.166031e-9).epsilon(2e-6));
  CHECK(m3 == Approx(4.042333e-9).epsilon(2e-6));
}

TEST_CASE("moving force: measured order of convergence in dt >= 1.95", "[validation]") {
  // ζ = 3 % Rayleigh, where the FE's spatial error (2e-4) is below the time errors measured.
  for (const std::string integrator : {"wilson", "newmark"}) {
    std::vector<double> errors;
    for (const double dt : {0.005, 0.0025, 0.00125}) {
      const Scenario s = case_scenario(0.03, integrator, dt);
      const Bridge bridge(s.beam, s.damping);
      errors.push_back(compare(simulate_crossing(bridge, s, SmoothRoad()), series(bridge, 0.03))
                           .max_error_relative);
    }
    const double order = std::log2(errors[0] / errors[1]);
    INFO(integrator << ": errors " << errors[0] << " " << errors[1] << " " << errors[2]);
    CHECK(order >= 1.95);
  }
}

// The α-family, Bathe's composite scheme and the central difference against the same series
// (docs/theory.md §4.3, §4.9, §4.10): the implicit three at Δt = 1 ms with the tolerances above
// and the order of the same error in Δt (5 → 2.5 → 1.25 ms, ζ = 3 %) ≥ 1.95; the central
// difference within its stability limit (ω_max Δt ≤ 2: Δt ≤ 27.7 µs for the 20 elements, run at
// 25 µs) with the same tolerances, and its order against the same mesh integrated at Δt/32 (the
// series' mesh error, 2e-4, is far above its time error at such steps).
TEST_CASE("moving force: the alpha family and Bathe at dt = 1 ms, and their order in dt",
          "[validation]") {
  for (const std::string integrator : {"generalized_alpha", "hht", "bathe"}) {
    for (const double zeta : {0.0, 0.03}) {
      const Scenario s = case_scenario(zeta, integrator, 1e-3);
      const Bridge bridge(s.beam, s.damping);
      const CrossingResult r = simulate_crossing(bridge, s, SmoothRoad());
      const Comparison c = compare(r, series(bridge, zeta));
      const double tolerance = zeta == 0.0 ? 3e-3 : 5e-4;
      INFO(integrator << " zeta " << zeta << ": max FE " << c.max_fe << " ref " << c.max_ref
                      << " t " << c.t_max_fe << " vs " << c.t_max_ref);
      CHECK(std::abs(c.max_fe - c.max_ref) / c.max_ref < tolerance);
      CHECK(std::abs(c.t_max_fe - c.t_max_ref) <= 1e-3 + 1e-9);
      // Bathe's two sub-steps: one factorisation each for the whole run.
      CHECK(r.counters.n_factorizations == (integrator == "bathe" ? 2 : 1));
    }
    std::vector<double> errors;
    for (const double dt : {0.005, 0.0025, 0.00125}) {
      const Scenario s = case_scenario(0.03, integrator, dt);
      const Bridge bridge(s.beam, s.damping);
      errors.push_back(compare(simulate_crossing(bridge, s, SmoothRoad()), series(bridge, 0.03))
                           .max_error_relative);
    }
    INFO(integrator << ": errors " << errors[0] << " " << errors[1] << " " << errors[2]);
    CHECK(std::log2(errors[0] / errors[1]) >= 1.95);
  }
}

TEST_CASE("moving force: the central difference within its stability limit, and its order",
          "[validation]") {
  for (const double zeta : {0.0, 0.03}) {
    const Scenario s = case_scenario(zeta, "central_difference", 2.5e-5);
    const Bridge bridge(s.beam, s.damping);
    const CrossingResult r = simulate_crossing(bridge, s, SmoothRoad());
    const Comparison c = compare(r, series(bridge, zeta));
    const double tolerance = zeta == 0.0 ? 3e-3 : 5e-4;
    INFO("zeta " << zeta << ": max FE " << c.max_fe << " ref " << c.max_ref);
    CHECK(std::abs(c.max_fe - c.max_ref) / c.max_ref < tolerance);
    CHECK(std::abs(c.t_max_fe - c.t_max_ref) <= 1e-3 + 1e-9);
    CHECK(r.counters.n_factorizations == 1);
  }
  // Order: max_t |w − w_fine| / max |w_fine| at the steps of the coarsest run, w_fine the same
  // mesh at 25 µs/32 (its own error ~1/1024 of the coarsest, 1/64 of the finest compared).
  const auto midspan = [](double dt) {
    Scenario s = case_scenario(0.03, "central_difference", dt);
    const Bridge bridge(s.beam, s.damping);
    return simulate_crossing(bridge, s, SmoothRoad()).history.column("bridge_mid_disp");
  };
  const double coarse = 2.5e-5;
  const std::vector<double> fine = midspan(coarse / 32);
  std::vector<double> errors;
  for (const int divisor : {1, 2, 4}) {
    const std::vector<double> w = midspan(coarse / divisor);
    const std::size_t stride = static_cast<std::size_t>(32 / divisor);
    double d = 0, peak = 0;
    for (std::size_t k = 0; k * stride < fine.size() && k < w.size(); ++k) {
      d = std::max(d, std::abs(w[k] - fine[k * stride]));
      peak = std::max(peak, std::abs(fine[k * stride]));
    }
    errors.push_back(d / peak);
  }
  INFO("central difference errors " << errors[0] << " " << errors[1] << " " << errors[2]);
  CHECK(std::log2(errors[0] / errors[1]) >= 1.9);
  CHECK(std::log2(errors[1] / errors[2]) >= 1.9);
}

TEST_CASE("moving force: IDA error falls as rtol falls", "[validation]") {
  double previous = 1;
  for (const double rtol : {1e-4, 1e-6}) {
    Scenario s = case_scenario(0.03, "ida", 1e-3);
    std::get<IdaOptions>(s.solver.integrator).rtol = rtol;
    std::get<IdaOptions>(s.solver.integrator).atol = rtol * 1e-4;
    const Bridge bridge(s.beam, s.damping);
    const double error = compare(simulate_crossing(bridge, s, SmoothRoad()), series(bridge, 0.03))
                             .max_error_relative;
    INFO("rtol " << rtol << " error " << error);
    CHECK(error < previous);
    previous = error;
  }
}

TEST_CASE("moving force: free vibration after the load leaves", "[validation]") {
  // Undamped. (1) Mode 1's free-vibration amplitude, projected from the FE state (mass-orthogonal
  // projection on the FE's first mode, scaled to unit midspan value), against Frýba's formula
  // A_1 = 2 v0 α |cos(π/2α)|/(1 − α²) = 6.515860e-10 m/N (docs/theory.md §3.1), within 0.5 %, at
  // every step of 2 s after exit. (2) Wilson: max |w(L/2)| after exit against the 60-mode series
  // (6.487050e-10 m/N) within 1 % — Newmark keeps the FE's high modes ringing at FE (not exact)
  // frequencies, so only the modal amplitude is compared for it.
  const Bridge bridge(BeamSpec{}, RayleighSpec{0.0, 1, 2});
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> modes(Matrix(bridge.stiffness()),
                                                               Matrix(bridge.mass()));
  Vector phi1 = modes.eigenvectors().col(0);
  const double omega1 = std::sqrt(modes.eigenvalues()[0]);
  phi1 /= bridge.beam().locate(7.5).interpolate(phi1);
  const Vector m_phi1 = bridge.mass() * phi1;
  const double modal_mass = phi1.dot(m_phi1);
  const auto f = series(bridge, 0.0);
  const double a1 = f.undamped_residual_amplitude(1);
  CHECK(a1 / 1e5 == Approx(6.515860e-10).epsilon(1e-5));

  for (const std::string integrator : {"wilson", "newmark"}) {
    Scenario s = case_scenario(0.0, integrator, 1e-3);
    MovingForceSystem system(bridge, MovingForce{1e5, 20.0, 0.0});
    auto stepper = make_integrator(s.solver.integrator);
    State state;
    state.u = Vector::Zero(system.n_dofs());
    state.v = Vector::Zero(system.n_dofs());
    struct Amplitude final : Observer {
      const Vector& m_phi1;
      double modal_mass, omega1, lo = 1e300, hi = 0, w_max = 0;
      BeamLocation mid;
      Amplitude(const Vector& m, double mm, double w, BeamLocation l)
          : m_phi1(m), modal_mass(mm), omega1(w), mid(l) {}
      void observe(const State& st) override {
        if (st.t <= 0.75 + 1e-9) return;
        const double q = m_phi1.dot(st.u) / modal_mass, dq = m_phi1.dot(st.v) / modal_mass;
        const double amplitude = std::hypot(q, dq / omega1);
        lo = std::min(lo, amplitude);
        hi = std::max(hi, amplitude);
        w_max = std::max(w_max, std::abs(mid.interpolate(st.u)));
      }
    } observer(m_phi1, modal_mass, omega1, bridge.beam().locate(7.5));
    integrate(system, *stepper, state, 1e-3, 2750, observer);
    INFO(integrator << ": mode-1 amplitude " << observer.lo / 1e5 << " .. " << observer.hi / 1e5
                    << " m/N, A_1 " << a1 / 1e5 << "; max |w| " << observer.w_max / 1e5);
    CHECK(std::abs(observer.lo - a1) / a1 < 5e-3);
    CHECK(std::abs(observer.hi - a1) / a1 < 5e-3);
    if (integrator == "wilson") {
      double reference = 0;
      for (double t = 0.751; t <= 2.75; t += 1e-3)
        reference = std::max(reference, std::abs(f.deflection_up(7.5, t)));
      CHECK(reference / 1e5 == Approx(6.487050e-10).epsilon(2e-3));
      CHECK(std::abs(observer.w_max - reference) / reference < 1e-2);
    }
  }
}

// The quarter-span probe (bridge_quarter_disp) against the same series evaluated at x = L/4:
// the probe is a second sensor location, not a second midspan, so it must follow the series there
// with the midspan's tolerance (docs/theory.md §8.3), and differ from the midspan history.
TEST_CASE("moving force: quarter-span deflection against Fryba's series at L/4", "[validation]") {
  const Scenario s = case_scenario(0.03, "newmark", 1e-3);
  const Bridge bridge(s.beam, s.damping);
  const CrossingResult r = simulate_crossing(bridge, s, SmoothRoad());
  const ref::FrybaMovingForce f = series(bridge, 0.03);
  const auto t = r.history.column("t");
  const auto w = r.history.column("bridge_quarter_disp");
  const auto w_mid = r.history.column("bridge_mid_disp");
  double max_ref = 0, max_fe = 0, max_diff = 0, max_mid_gap = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double wr = f.deflection_up(3.75, t[i]);
    max_ref = std::max(max_ref, -wr);
    max_fe = std::max(max_fe, -w[i]);
    max_diff = std::max(max_diff, std::abs(w[i] - wr));
    max_mid_gap = std::max(max_mid_gap, std::abs(w[i] - w_mid[i]));
  }
  INFO("max FE " << max_fe << " m, ref " << max_ref << " m, max |diff| " << max_diff << " m");
  CHECK(std::abs(max_fe - max_ref) / max_ref < 5e-4);
  CHECK(max_diff / max_ref < 1e-2);
  CHECK(max_mid_gap > 0.1 * max_ref);  // really another location
}
