// Bridges as real bridges (supports, damage kinds, sensors): each case against an independent
// reference with its tolerance stated (docs/theory.md §2.4–2.6).
//   * natural frequencies of clamped–clamped, clamped–pinned and cantilever beams and of a beam on
//     two vertical end springs, against the exact roots of their characteristic equations
//     (validation/common/beam_modes.hpp, found numerically from the 4×4 boundary determinant);
//   * static bending moment and shear at sensors under a point load anywhere, against beam theory
//     (simply supported, two-span continuous = statically indeterminate, cantilever);
//   * a moving force on a clamped–clamped beam against a modal series with the exact modes;
//   * mass damage lowering f1 as a converged fine mesh says.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "common/beam_modes.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/modal_analysis.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

constexpr double length = 15.0, ej = 3.5e10 * 0.5273, mu = 28125.0;  // the seed beam

BeamSpec seed_beam(int elements, std::vector<Support> supports) {
  BeamSpec spec;
  spec.elements_per_span = elements;
  spec.supports = std::move(supports);
  return spec;
}

Support at(double x, SupportCondition vertical, SupportCondition rotational) {
  return {x, vertical, rotational};
}

std::vector<double> fe_omegas(const BeamSpec& spec, int count) {
  const BeamStructure beam(spec);
  return lowest_circular_frequencies(beam.stiffness(), beam.mass(), count);
}

std::vector<double> exact_omegas(const ref::EndCondition& left, const ref::EndCondition& right,
                                 int count) {
  const auto betas = ref::roots(
      [&](double b) { return ref::characteristic(b, length, left, right); }, 20.0 / length, count);
  std::vector<double> omega;
  for (double b : betas) omega.push_back(ref::omega_of(b, ej, mu));
  return omega;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST_CASE("bridges: clamped-clamped, clamped-pinned and cantilever frequencies vs exact roots",
          "[validation][bridges]") {
  const auto fixed = SupportCondition::fixed(), free = SupportCondition::free();
  struct Case {
    const char* name;
    std::vector<Support> supports;
    ref::EndCondition left, right;
    double beta_l_1;  // the textbook value of β1 L, a check of the root finder itself
  };
  const Case cases[] = {
      {"clamped-clamped", {at(0, fixed, fixed), at(length, fixed, fixed)}, ref::clamped_end(),
       ref::clamped_end(), 4.730040745},
      {"clamped-pinned", {at(0, fixed, fixed), at(length, fixed, free)}, ref::clamped_end(),
       ref::pinned_end(), 3.926602312},
      {"cantilever", {at(0, fixed, fixed)}, ref::clamped_end(), ref::free_end(), 1.875104069},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::vector<double> exact = exact_omegas(c.left, c.right, 4);
    REQUIRE(exact.size() == 4);
    CHECK(std::sqrt(exact[0] / std::sqrt(ej / mu)) * length == Approx(c.beta_l_1).epsilon(1e-9));
    // Hermite elements with consistent mass: the error falls as h^4. Tolerance 3e-5 on the first
    // four modes at 40 elements (measured: at most 1.1e-5, clamped-clamped mode 4; mode 1 below
    // 1e-8), and the measured order between 20 and 40 elements at least 3.8 (measured 3.99).
    const std::vector<double> fe = fe_omegas(seed_beam(40, c.supports), 4);
    const std::vector<double> coarse = fe_omegas(seed_beam(20, c.supports), 4);
    for (int i = 0; i < 4; ++i) {
      const double order =
          std::log2(relative(coarse[i], exact[i]) / relative(fe[i], exact[i]));
      INFO("mode " << i + 1 << ": FE " << fe[i] << " exact " << exact[i] << ", order " << order);
      CHECK(relative(fe[i], exact[i]) < 3e-5);
      CHECK(order > 3.8);
    }
  }
}

TEST_CASE("bridges: beam on two vertical end springs vs the exact transcendental solution",
          "[validation][bridges]") {
  // Free rotation, springs k at both ends: the rigid bounce (√(2k/μL) = 21.8 rad/s for k = 1e8)
  // and the first bending mode (35.5 rad/s pinned) interact, and pitch follows.
  for (double k : {1e8, 1e9, 1e10}) {
    INFO("k = " << k << " N/m");
    const auto spring = SupportCondition::spring(k), free = SupportCondition::free();
    const std::vector<double> exact =
        exact_omegas(ref::spring_end(k / ej, true), ref::spring_end(k / ej, false), 4);
    REQUIRE(exact.size() == 4);
    const std::vector<double> fe = fe_omegas(seed_beam(40, {at(0, spring, free),
                                                             at(length, spring, free)}),
                                             4);
    for (int i = 0; i < 4; ++i) {
      INFO("mode " << i + 1 << ": FE " << fe[i] << " exact " << exact[i]);
      CHECK(relative(fe[i], exact[i]) < 3e-5);  // as the cases above (measured up to 4.5e-6)
    }
  }
}

namespace {

/// A point load P [N, downward] at a: the exact bending moment (sagging +) and shear (dM/dx) at x
/// for three statically different beams, from equilibrium and (two-span) the three-moment
/// equation.
struct Statics {
  double moment, shear;
};

Statics simply_supported(double span, double a, double p, double x) {
  const double ra = p * (span - a) / span;
  return {ra * x - (x > a ? p * (x - a) : 0.0), ra - (x > a ? p : 0.0)};
}

/// Two equal spans L (supports 0, L, 2L), load in span 1 or 2. Middle-support moment from the
/// three-moment equation: M_B = −P a b (L + a')/(4 L²) with a' the distance from the outer
/// support... written here for a load at distance c from the OUTER support of its span:
/// M_B = −P c (L² − c²)/(4 L²).
Statics two_span(double l, double a, double p, double x) {
  const bool first = a <= l;
  const double c = first ? a : 2 * l - a;  // from the outer support of the loaded span
  const double mb = -p * c * (l * l - c * c) / (4 * l * l);
  // Mirror so the load is in span 1 at distance c; evaluate at the mirrored x.
  const double xm = first ? x : 2 * l - x;
  double moment, shear;
  if (xm <= l) {
    const double ra = p * (l - c) / l + mb / l;  // left outer reaction
    moment = ra * xm - (xm > c ? p * (xm - c) : 0.0);
    shear = ra - (xm > c ? p : 0.0);
  } else {
    // Unloaded span, moment linear from M_B at L to 0 at 2L.
    moment = mb * (2 * l - xm) / l;
    shear = -mb / l;
  }
  return {moment, first ? shear : -shear};  // shear changes sign under mirroring
}

Statics cantilever(double span, double a, double p, double x) {
  // Clamped at 0, free at span: hogging moment −P (a − x) for x < a.
  (void)span;
  return {x < a ? -p * (a - x) : 0.0, x < a ? p : 0.0};
}

/// Runs a slow moving force over `spec` with sensors and the static response, and compares every
/// row's static moment and shear at each sensor with `exact`.
void check_statics(BeamSpec spec, const std::vector<double>& sensors,
                   const std::function<Statics(double a, double x)>& exact) {
  Scenario s;
  s.beam = std::move(spec);
  s.load = MovingForceLoad{1e5};
  s.motion = {25.0, 0.0};
  s.solver.dt = 1e-3;
  for (std::size_t i = 0; i < sensors.size(); ++i)
    s.sensors.sensors.push_back({"s" + std::to_string(i + 1), sensors[i]});
  s.sensors.quantities = {SensorQuantity::moment, SensorQuantity::shear};
  s.sensors.static_response = true;
  const CrossingResult r = simulate_crossing(s);
  const auto xf = r.history.column("x_front");
  double m_scale = 0, v_scale = 0, m_err = 0, v_err = 0;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const auto m = r.history.column("s" + std::to_string(i + 1) + "_moment_static");
    const auto v = r.history.column("s" + std::to_string(i + 1) + "_shear_static");
    for (std::size_t row = 0; row < xf.size(); ++row) {
      if (!(xf[row] >= 0 && xf[row] <= s.beam.total_length())) continue;
      const Statics e = exact(xf[row], sensors[i]);
      m_scale = std::max(m_scale, std::abs(e.moment));
      v_scale = std::max(v_scale, std::abs(e.shear));
      m_err = std::max(m_err, std::abs(m[row] - e.moment));
      // Shear jumps by P where the load passes the sensor: compare off the jump only.
      if (std::abs(xf[row] - sensors[i]) > 1e-6) v_err = std::max(v_err, std::abs(v[row] - e.shear));
    }
  }
  INFO("moment error " << m_err << " of " << m_scale << ", shear error " << v_err << " of "
                       << v_scale);
  // The nodal values of the Hermite solution are exact for point loads and the load's part in
  // its element is added in closed form: agreement to round-off. Tolerance 1e-9 of the peak.
  CHECK(m_err < 1e-9 * m_scale);
  CHECK(v_err < 1e-9 * v_scale);
}

}  // namespace

TEST_CASE("bridges: static moment and shear at sensors vs beam theory, any load position",
          "[validation][bridges]") {
  const auto fixed = SupportCondition::fixed(), free = SupportCondition::free();
  SECTION("simply supported, sensors at nodes and between them") {
    check_statics(seed_beam(20, {}), {3.0, 7.5, 7.9, 11.3},
                  [](double a, double x) { return simply_supported(length, a, 1e5, x); });
  }
  SECTION("two continuous spans (statically indeterminate), sensors on both spans") {
    BeamSpec spec;
    spec.span_lengths = {30, 30};
    spec.elements_per_span = 16;
    check_statics(spec, {7.3, 15.0, 26.1, 29.9, 33.0, 44.4, 55.5},
                  [](double a, double x) { return two_span(30.0, a, 1e5, x); });
  }
  SECTION("cantilever") {
    check_statics(seed_beam(20, {at(0, fixed, fixed)}), {0.0, 4.1, 10.0},
                  [](double a, double x) { return cantilever(length, a, 1e5, x); });
  }
  (void)free;
}

TEST_CASE("bridges: moving force on a clamped-clamped beam vs the exact-mode series",
          "[validation][bridges]") {
  // Undamped; P = 1e5 N at v = 20 m/s. Reference: q_n'' + ω_n² q_n = −P φ_n(vt)/(μ ∫φ_n²), from
  // rest, by Duhamel's integral evaluated with the trapezoid rule on 1e-5 s; 8 exact modes (the
  // static truncation of the deflection beyond mode 8 is < 1e-4 of the peak).
  const double p = 1e5, v = 20.0, t_end = length / v;
  const auto betas = ref::roots(
      [&](double b) {
        return ref::characteristic(b, length, ref::clamped_end(), ref::clamped_end());
      },
      40.0 / length, 8);
  REQUIRE(betas.size() == 8);
  struct Mode {
    ref::ClampedMode shape;
    double omega, norm;  // ∫φ² dx
  };
  std::vector<Mode> modes;
  for (double b : betas) {
    const ref::ClampedMode phi = ref::clamped_mode(b, length);
    double norm = 0;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
      const double x = length * i / n;
      norm += (i == 0 || i == n ? 0.5 : 1.0) * phi(x) * phi(x) * length / n;
    }
    modes.push_back({phi, ref::omega_of(b, ej, mu), norm});
  }
  const auto reference_midspan = [&](double t) {
    // w(L/2, t) upward = Σ φ_n(L/2) q_n(t), q_n = −P/(μ N_n ω_n) ∫₀ᵗ φ_n(vτ) sin ω_n (t − τ) dτ.
    double w = 0;
    const int n = std::max(2, static_cast<int>(t / 1e-5));
    for (const Mode& m : modes) {
      double integral = 0;
      for (int i = 0; i <= n; ++i) {
        const double tau = t * i / n;
        integral += (i == 0 || i == n ? 0.5 : 1.0) * m.shape(v * tau) *
                    std::sin(m.omega * (t - tau)) * t / n;
      }
      w += m.shape(0.5 * length) * (-p / (mu * m.norm * m.omega)) * integral;
    }
    return w;
  };

  Scenario s;
  s.beam = seed_beam(40, {at(0, SupportCondition::fixed(), SupportCondition::fixed()),
                          at(length, SupportCondition::fixed(), SupportCondition::fixed())});
  s.damping.damping_ratio = 0.0;
  s.load = MovingForceLoad{p};
  s.motion = {v, 0.0};
  s.solver.dt = 1e-4;
  s.solver.integrator = NewmarkOptions{};
  s.solver.end_time = t_end;
  const CrossingResult r = simulate_crossing(s);
  const auto t = r.history.column("t");
  const auto w = r.history.column("bridge_mid_disp");
  double peak = 0, error = 0;
  for (std::size_t i = 0; i < t.size(); i += 50) {
    const double wr = reference_midspan(t[i]);
    peak = std::max(peak, std::abs(wr));
    error = std::max(error, std::abs(w[i] - wr));
  }
  INFO("max |w_FE - w_series| = " << error << " m of a peak " << peak << " m");
  // Tolerance 2e-3 of the peak (measured 1.0e-3): the series' truncation (< 1e-4) plus
  // Newmark's period error at 1e-4 s (ω1 Δt = 0.008) and the mesh (h^4).
  CHECK(error < 2e-3 * peak);
}

TEST_CASE("bridges: mass damage lowers f1 as a converged fine mesh says",
          "[validation][bridges]") {
  // +50 % mass over [6.2, 8.9] m (not on element boundaries: the overlap rule is exercised) and a
  // linear EJ profile from 1 to 0.8 along the deck. Reference: the same beam on 1280 elements
  // (the partly covered elements' error falls as h; at 1280 elements it is below 1e-6).
  BeamSpec damaged;
  damaged.mass_damage = {{6.2, 8.9, 1.5}};
  const auto f1 = [&](int elements, const BeamSpec& base) {
    BeamSpec spec = base;
    spec.elements_per_span = elements;
    return fe_omegas(spec, 1).front() / (2 * M_PI);
  };
  const double healthy = f1(1280, BeamSpec{});
  const double fine = f1(1280, damaged);
  const double coarse = f1(20, damaged), medium = f1(80, damaged);
  INFO("f1 healthy " << healthy << " Hz, damaged fine " << fine << ", 80 el " << medium
                     << ", 20 el " << coarse);
  CHECK(fine < healthy * 0.95);  // a 50 % heavier middle fifth: f1 down by ~8 %
  // Measured: 1.7e-5 at 80 elements, 2.3e-4 at 20.
  CHECK(relative(medium, fine) < 1e-4);
  CHECK(relative(coarse, fine) < 1e-3);
  CHECK(relative(medium, fine) < relative(coarse, fine));  // converging

  BeamSpec tapered;
  tapered.stiffness_profile.source = "linear";
  tapered.stiffness_profile.x = {0.0, length};
  tapered.stiffness_profile.factor = {1.0, 0.8};
  const double tapered_fine = f1(1280, tapered), tapered_coarse = f1(20, tapered);
  INFO("tapered EJ: f1 " << tapered_coarse << " Hz (20 el), " << tapered_fine << " (1280 el)");
  CHECK(relative(tapered_coarse, tapered_fine) < 1e-4);  // measured 4e-6
  CHECK(tapered_fine < healthy);
}
