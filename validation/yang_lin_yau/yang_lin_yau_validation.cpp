// Light sprung mass crossing the seed bridge: the FE vehicle acceleration against the closed form
// of Yang, Lin & Yau (2004, JSV 272:471–493; docs/theory.md §3.3, §8.6), yang_lin_yau_closed_form /
// yang_lin_yau_lines in validation/common/modal_vbi_reference.hpp, and against the coupled modal
// reference (solve_modal_vbi) of the same sprung mass. Neither shares code with include/vbi.
//
// Problem: m_v = 1000 kg on k_v = 1e5 N/m (f_v = 1.5915 Hz), undamped, v = 20 m/s, undamped seed
// bridge, smooth road, from rest at x = 0, over the crossing 0 ≤ t ≤ L/v = 0.75 s. The FE has no
// single-DOF sprung mass, so it runs a quarter car whose axle is a nearly massless, very stiff
// link: m_u = 0.01 kg, k_t = 1e9 N/m (config.ini). Its hop mode (f = 5e4 Hz) is a constraint,
// not a dynamic mode: it is never resolved (ωΔt ≈ 300 at 1 ms), it is not excited (smooth road,
// start in equilibrium, contact continuous), and both integrators are unconditionally stable (the
// results do not change between m_u = 1 and 0.01 kg: measured). The closed form and the modal
// reference are evaluated for the FE's effective sprung mass: weight (m_s + m_u) g and stiffness
// k_s k_t/(k_s + k_t) (f_v = 1.59147 Hz, 5e-5 below 1.5915 Hz).
//
// What the physics allows (measured here):
//  * The closed form is ONE mode; the vehicle acceleration of a light vehicle also carries the
//    quasi-static lines 2jΩ (Ω = πv/L) and the lines ω_j ± jΩ of modes j ≥ 2. They are large: the
//    coupled modal reference with 20 modes differs from the one-mode closed form by 10.2 % of the
//    peak; the FE by the same. So the time history is compared with the closed form SUMMED OVER
//    MODES (each mode j exactly as YLY's mode 1 with ω_j, jΩ and D_j = D/j⁴; modes 1..40,
//    `mode_summed_lines`, which reduces to yang_lin_yau_closed_form for one mode to 1e-12),
//    and the four lines are fitted with the higher-mode lines (modes 2..10) in the basis.
//  * Interaction (the vehicle inertia force on the bridge, neglected by the closed form):
//    coupled 20-mode reference vs the mode-summed closed form 6.8e-4 of peak (0.060 % for one
//    mode, validation/README.md; ≈ max|y''|/g, well below the m_v/(μL) = 0.24 % of docs/theory.md
//    §3.3).
// Checks and tolerances (max_t |diff| / max_t |ref|; fitted amplitudes relative):
//  * FE vs coupled modal reference (same physics): < 0.3 % at Δt = 1 ms, < 0.07 % at 0.25 ms.
//  * FE vs mode-summed closed form: < 0.3 % at 1 ms, < 0.12 % at 0.25 ms (interaction + time).
//  * FE vs one-mode closed form: 10.2 %, equal to the modal reference's difference within 2 %.
//  * Line amplitudes (least squares, frequencies known, cosines since the response starts from
//    rest, 0 ≤ t ≤ 0.75 s): driving and f_b ± v/2L within 0.5 % of yang_lin_yau_lines, the f_v
//    line within 0.1 % of the mode-summed closed form (−5.0 % from the one-mode value: higher modes
//    feed it). The plain four-cosine fit is biased by the higher-mode lines (f_v −6.7 %, driving
//    −1.4 %, f_b− −7.8 %, f_b+ +6.1 %); fitting the mode-summed closed form gives the same biases
//    (equal within 0.5 %).
//  * Line frequencies, each found by minimising the fit residual over it with the others held:
//    within 0.1 % of f_v, v/L, f_b ∓ v/(2L).
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "common/modal_vbi_reference.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

constexpr double gravity = 9.81;  // [m/s²]

Scenario make_scenario(const std::string& integrator, double dt) {
  Config config =
      Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/yang_lin_yau/config.ini", {});
  config.set("solver.integrator", integrator);
  config.set("solver.dt", format_number(dt));
  return read_scenario(config);
}

ref::SimplySupportedBeam beam_of(const Scenario& s) {
  return {s.beam.span_lengths.front(), s.beam.youngs_modulus * s.beam.second_moment_of_area,
          s.beam.mass_per_length};
}

/// The sprung mass equivalent to the FE's quarter car (massless-axle limit): mass m_s + m_u [kg]
/// for the weight, series stiffness, and the stiffness scaled so that sqrt(k/m) is the body
/// frequency sqrt(k_eq/m_s).
struct SprungMass {
  double mass, stiffness;
};
SprungMass equivalent_sprung_mass(const Scenario& s) {
  const Axle& a = vehicle_of(s)->axles.front();
  const double k_eq =
      a.suspension_stiffness * a.tyre_stiffness / (a.suspension_stiffness + a.tyre_stiffness);
  const double m = vehicle_of(s)->body_mass + a.unsprung_mass;
  return {m, k_eq * m / vehicle_of(s)->body_mass};
}

/// One cosine line of the vehicle acceleration: coefficient [m/s²] of cos(ω t), ω [rad/s].
struct Line {
  double omega, coefficient;
};

/// The Yang–Lin–Yau closed form summed over modes 1..n_modes: mode j is YLY's mode 1 with ω_b →
/// ω_j, ω → jΩ and D → D_j = −2 m g/(μ L ω_j²) (= D/j⁴). Lines: per mode 2jΩ, ω_j − jΩ, ω_j + jΩ,
/// and the vehicle line ω_v (its coefficient ω_v² Σ H collects every mode). First entry: ω_v;
/// then mode 1's driving, f_b−, f_b+; then the other modes.
std::vector<Line> mode_summed_lines(const ref::SimplySupportedBeam& b, double mass,
                                    double stiffness, double speed, int n_modes) {
  const double big_omega = ref::pi * speed / b.length;
  const double omega_v = std::sqrt(stiffness / mass);
  std::vector<Line> lines{{omega_v, 0.0}};
  for (int j = 1; j <= n_modes; ++j) {
    const double wj = b.circular_frequency(j), s = j * big_omega / wj;
    const double d = -2.0 * mass * gravity / (b.mass_per_length * b.length * wj * wj);
    const double c = d / (2.0 * (1.0 - s * s));
    const double amplitude[4] = {c, -c, -c * s, c * s};
    const double omega[4] = {0.0, 2.0 * j * big_omega, wj - j * big_omega, wj + j * big_omega};
    for (int k = 0; k < 4; ++k) {
      const double h = amplitude[k] / (1.0 - omega[k] * omega[k] / (omega_v * omega_v));
      lines.front().coefficient += h * omega_v * omega_v;
      if (k > 0) lines.push_back({omega[k], -omega[k] * omega[k] * h});
    }
  }
  return lines;
}

double evaluate(const std::vector<Line>& lines, double t) {
  double sum = 0;
  for (const Line& l : lines) sum += l.coefficient * std::cos(l.omega * t);
  return sum;
}

/// max |a − b| / max |b|.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, p = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    p = std::max(p, std::abs(b[i]));
  }
  return d / p;
}

struct Fit {
  Eigen::VectorXd coefficients;
  double residual;  ///< ||fit − y|| / ||y||
};

/// Least-squares fit of Σ_k a_k cos(ω_k t) to y(t).
Fit fit_cosines(const std::vector<double>& t, const std::vector<double>& y,
                const std::vector<double>& omega) {
  Eigen::MatrixXd a(t.size(), omega.size());
  Eigen::VectorXd b(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    b[i] = y[i];
    for (std::size_t k = 0; k < omega.size(); ++k) a(i, k) = std::cos(omega[k] * t[i]);
  }
  Fit f;
  f.coefficients = a.colPivHouseholderQr().solve(b);
  f.residual = (a * f.coefficients - b).norm() / b.norm();
  return f;
}

/// The fit basis: the first `n_lines` line frequencies of `lines`.
std::vector<double> frequencies(const std::vector<Line>& lines, std::size_t n_lines) {
  std::vector<double> omega;
  for (std::size_t k = 0; k < n_lines; ++k) omega.push_back(lines[k].omega);
  return omega;
}

/// Golden-section minimum of f on [lo, hi].
double minimise(const std::function<double(double)>& f, double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 50; ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

struct Crossing {
  std::vector<double> t, acc;  ///< FE body acceleration [m/s²] at t [s]
};

Crossing fe_crossing(const std::string& integrator, double dt) {
  const Scenario s = make_scenario(integrator, dt);
  const Bridge bridge(s.beam, s.damping);
  const CrossingResult r = simulate_crossing(bridge, s, SmoothRoad());
  return {r.history.column("t"), r.history.column("body_acc")};
}

/// Coupled modal reference of the equivalent sprung mass (20 undamped modes) on a 0.25 ms grid.
ref::ModalVbiHistory modal_reference(const Scenario& s) {
  const SprungMass v = equivalent_sprung_mass(s);
  ref::ModalVbiProblem p;
  p.beam = beam_of(s);
  p.n_modes = 20;
  p.vehicle = ref::sprung_mass(v.mass, v.stiffness);
  p.speed = s.motion.speed;
  p.gravity = gravity;
  std::vector<double> times;
  for (int k = 0; k <= 3000; ++k) times.push_back(k / 4000.0);
  return ref::solve_modal_vbi(p, times);
}

constexpr int summed_modes = 40;  // terms fall as 1/j⁴; 40 modes: truncation < 1e-7 of peak
constexpr int fitted_modes = 10;  // modes whose lines are in the fit basis

}  // namespace

TEST_CASE("yang-lin-yau: closed-form lines (docs/theory.md §3.3) and the mode-summed extension",
          "[validation]") {
  const Scenario s = make_scenario("wilson", 1e-3);
  const ref::SimplySupportedBeam b = beam_of(s);
  const ref::YangLinYauLines l = ref::yang_lin_yau_lines(b, 1000.0, 1e5, 20.0);
  CHECK(l.vehicle_frequency == Approx(1.5915).epsilon(5e-5));
  CHECK(l.driving_frequency == Approx(1.3333).epsilon(5e-5));
  CHECK(l.bridge_minus_frequency == Approx(4.9886).epsilon(5e-5));
  CHECK(l.bridge_plus_frequency == Approx(6.3219).epsilon(5e-5));
  CHECK(l.vehicle == Approx(4.386e-3).epsilon(2e-4));
  CHECK(l.driving == Approx(4.396e-3).epsilon(2e-4));
  CHECK(l.bridge_minus == Approx(2.451e-4).epsilon(3e-4));
  CHECK(l.bridge_plus == Approx(2.351e-4).epsilon(3e-4));
  // One mode of the extension is the reference's closed form, line by line and in time.
  const std::vector<Line> one = mode_summed_lines(b, 1000.0, 1e5, 20.0, 1);
  CHECK(std::abs(one[0].coefficient) == Approx(l.vehicle).epsilon(1e-12));
  CHECK(std::abs(one[1].coefficient) == Approx(l.driving).epsilon(1e-12));
  CHECK(std::abs(one[2].coefficient) == Approx(l.bridge_minus).epsilon(1e-12));
  CHECK(std::abs(one[3].coefficient) == Approx(l.bridge_plus).epsilon(1e-12));
  for (double t : {0.05, 0.31, 0.74})
    CHECK(evaluate(one, t) ==
          Approx(ref::yang_lin_yau_closed_form(b, 1000.0, 1e5, 20.0, t).vehicle_acceleration)
              .epsilon(1e-12));
  // The FE's effective sprung mass is within 1e-5 of the nominal one.
  const SprungMass v = equivalent_sprung_mass(s);
  CHECK(v.mass == Approx(1000.0).epsilon(1e-5));
  CHECK(std::sqrt(v.stiffness / v.mass) == Approx(std::sqrt(1e5 / 1000.0)).epsilon(1e-4));
}

TEST_CASE("yang-lin-yau: FE vehicle acceleration history vs closed form and modal reference",
          "[validation]") {
  const Scenario s = make_scenario("wilson", 1e-3);
  const ref::SimplySupportedBeam b = beam_of(s);
  const SprungMass v = equivalent_sprung_mass(s);
  const ref::ModalVbiHistory modal = modal_reference(s);
  const std::vector<Line> summed =
      mode_summed_lines(b, v.mass, v.stiffness, s.motion.speed, summed_modes);

  // Physics of the comparison, from the references alone: interaction and higher modes.
  std::vector<double> one_mode(modal.time.size()), all_modes(modal.time.size());
  for (std::size_t k = 0; k < modal.time.size(); ++k) {
    one_mode[k] =
        ref::yang_lin_yau_closed_form(b, v.mass, v.stiffness, s.motion.speed, modal.time[k])
            .vehicle_acceleration;
    all_modes[k] = evaluate(summed, modal.time[k]);
  }
  const double interaction = relative_difference(modal.body_acceleration, all_modes);
  const double higher_modes = relative_difference(modal.body_acceleration, one_mode);
  INFO("modal reference vs mode-summed closed form " << interaction << ", vs one-mode closed form "
                                                     << higher_modes);
  CHECK(interaction < 1e-3);  // measured 6.8e-4
  CHECK(higher_modes == Approx(0.103).epsilon(0.03));

  for (const std::string integrator : {"wilson", "newmark"})
    for (const double dt : {1e-3, 2.5e-4}) {
      const Crossing fe = fe_crossing(integrator, dt);
      std::vector<double> r_modal, r_one, r_all;
      for (double t : fe.t) {
        r_modal.push_back(
            modal.body_acceleration.at(static_cast<std::size_t>(std::lround(t * 4000.0))));
        r_one.push_back(ref::yang_lin_yau_closed_form(b, v.mass, v.stiffness, s.motion.speed, t)
                            .vehicle_acceleration);
        r_all.push_back(evaluate(summed, t));
      }
      const double vs_modal = relative_difference(fe.acc, r_modal);
      const double vs_all = relative_difference(fe.acc, r_all);
      const double vs_one = relative_difference(fe.acc, r_one);
      INFO(integrator << " dt " << dt << ": FE vs modal " << vs_modal
                      << ", vs mode-summed closed form " << vs_all << ", vs one-mode closed form "
                      << vs_one);
      CHECK(vs_modal < (dt == 1e-3 ? 3e-3 : 7e-4));
      CHECK(vs_all < (dt == 1e-3 ? 3e-3 : 1.2e-3));
      CHECK(vs_one == Approx(higher_modes).epsilon(0.02));
    }
}

TEST_CASE("yang-lin-yau: four spectral lines of the FE vehicle acceleration", "[validation]") {
  const Scenario s = make_scenario("wilson", 1e-3);
  const ref::SimplySupportedBeam b = beam_of(s);
  const SprungMass v = equivalent_sprung_mass(s);
  const ref::YangLinYauLines yly = ref::yang_lin_yau_lines(b, v.mass, v.stiffness, s.motion.speed);
  const std::vector<Line> summed =
      mode_summed_lines(b, v.mass, v.stiffness, s.motion.speed, summed_modes);
  // Signed one-mode coefficients: vehicle, driving, f_b−, f_b+.
  const std::vector<Line> one = mode_summed_lines(b, v.mass, v.stiffness, s.motion.speed, 1);
  const std::vector<double> basis = frequencies(summed, 4 + 3 * (fitted_modes - 1));
  const std::vector<double> four = frequencies(summed, 4);

  for (const std::string integrator : {"wilson", "newmark"}) {
    const Crossing fe = fe_crossing(integrator, 1e-3);
    std::vector<double> closed(fe.t.size());
    for (std::size_t k = 0; k < fe.t.size(); ++k) closed[k] = evaluate(summed, fe.t[k]);

    // Amplitudes with the higher-mode lines in the basis.
    const Eigen::VectorXd a = fit_cosines(fe.t, fe.acc, basis).coefficients;
    INFO(integrator << ": fitted f_v " << a[0] << " (mode-summed " << summed[0].coefficient
                    << ", one mode " << one[0].coefficient << "), driving " << a[1] << " ("
                    << one[1].coefficient << "), f_b- " << a[2] << " (" << one[2].coefficient
                    << "), f_b+ " << a[3] << " (" << one[3].coefficient << ")");
    CHECK(a[0] == Approx(summed[0].coefficient).epsilon(1e-3));
    CHECK(a[0] / one[0].coefficient - 1 == Approx(-0.050).margin(0.005));
    CHECK(std::abs(a[0]) / yly.vehicle - 1 == Approx(-0.050).margin(0.005));
    CHECK(a[1] == Approx(one[1].coefficient).epsilon(5e-3));
    CHECK(a[2] == Approx(one[2].coefficient).epsilon(5e-3));
    CHECK(a[3] == Approx(one[3].coefficient).epsilon(5e-3));
    CHECK(std::abs(a[1]) == Approx(yly.driving).epsilon(5e-3));
    CHECK(std::abs(a[2]) == Approx(yly.bridge_minus).epsilon(5e-3));
    CHECK(std::abs(a[3]) == Approx(yly.bridge_plus).epsilon(5e-3));

    // The plain four-cosine fit: biased by the higher-mode lines, as the closed form itself is.
    const Eigen::VectorXd p = fit_cosines(fe.t, fe.acc, four).coefficients;
    const Eigen::VectorXd q = fit_cosines(fe.t, closed, four).coefficients;
    for (int k = 0; k < 4; ++k) {
      INFO("four-cosine fit, line " << k << ": FE " << p[k] << ", mode-summed closed form " << q[k]
                                    << ", one-mode value " << one[k].coefficient << " (bias "
                                    << p[k] / one[k].coefficient - 1 << ")");
      CHECK(p[k] == Approx(q[k]).epsilon(5e-3));
    }

    // Frequencies: each line's frequency free in turn, the others held, residual minimised.
    for (int k = 0; k < 4; ++k) {
      const double omega = minimise(
          [&](double w) {
            std::vector<double> trial = basis;
            trial[k] = w;
            return fit_cosines(fe.t, fe.acc, trial).residual;
          },
          0.9 * basis[k], 1.1 * basis[k]);
      INFO("line " << k << ": fitted frequency " << omega / (2 * ref::pi) << " Hz, closed form "
                   << basis[k] / (2 * ref::pi) << " Hz");
      CHECK(omega == Approx(basis[k]).epsilon(1e-3));
    }
  }
}
