// Self-checks of the independent reference solutions in validation/common (Frýba series, modal VBI
// reference, Yang–Lin–Yau closed form) against the numbers of docs/theory.md §2.2, §2.3, §3.1 and
// §3.3, against exact limits, and against each other. Nothing here uses the FE code.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstddef>
#include <functional>
#include <vector>

#include "common/fryba_series.hpp"
#include "common/modal_vbi_reference.hpp"

namespace {

using namespace vbi::reference;

/// The seed bridge of docs/theory.md §1.2: L = 15 m, μ = 28 125 kg/m, J = 0.5273 m⁴,
/// E = 3.5e10 N/m².
SimplySupportedBeam seed_beam() { return {15.0, 3.5e10 * 0.5273, 28125.0}; }

/// Does `value` round to `printed`, a number printed with `digits` significant digits? Allows 0.6
/// of a unit of the last printed digit (0.5 is exact rounding; the rest absorbs solver noise).
bool rounds_to(double value, double printed, int digits) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(printed))) - (digits - 1));
  return std::abs(value - printed) <= 0.6 * unit;
}

#define CHECK_DIGITS(value, printed, digits)                                            \
  do {                                                                                  \
    const double check_value_ = (value);                                                \
    INFO(#value << " = " << check_value_ << ", table " << (printed) << " (" << (digits) \
                << " digits)");                                                         \
    CHECK(rounds_to(check_value_, (printed), (digits)));                                \
  } while (false)

double max_abs(const std::vector<double>& a) {
  double m = 0.0;
  for (double x : a) m = std::max(m, std::abs(x));
  return m;
}

/// max |a − b| / max |b| over the first n samples (all if n = 0).
double relative_difference(const std::vector<double>& a, const std::vector<double>& b,
                           std::size_t n = 0) {
  if (n == 0) n = b.size();
  double d = 0.0;
  double r = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    d = std::max(d, std::abs(a[k] - b[k]));
    r = std::max(r, std::abs(b[k]));
  }
  return d / r;
}

std::vector<double> time_grid(double dt, int n_steps) {
  std::vector<double> t;
  for (int k = 0; k <= n_steps; ++k) t.push_back(k * dt);
  return t;
}

/// The T1 / T2 test vehicles of docs/theory.md §1.2.
RigidBodyVehicle t1_vehicle() { return quarter_car(16200.0, 700.0, 4.0e5, 1.0e4, 1.75e6); }
Axle t2_axle() {
  Axle a;
  a.unsprung_mass = 700.0;
  a.suspension_stiffness = 4.0e5;
  a.suspension_damping = 1.0e4;
  a.tyre_stiffness = 1.75e6;
  return a;
}
RigidBodyVehicle t2_vehicle() {
  return half_car(16200.0, 93000.0, 2.75, 2.75, t2_axle(), t2_axle());
}

/// Scales every mass, stiffness and damping of a vehicle by f: same frequencies and damping ratios,
/// weight × f.
RigidBodyVehicle scaled(RigidBodyVehicle v, double f) {
  v.body_mass *= f;
  v.pitch_inertia *= f;
  for (Axle& a : v.axles) {
    a.unsprung_mass *= f;
    a.suspension_stiffness *= f;
    a.suspension_damping *= f;
    a.tyre_stiffness *= f;
    a.tyre_damping *= f;
  }
  return v;
}

/// Classical fixed-step RK4 for a small ODE system, used as a second, independently written
/// implementation of the same equations (it restarts nothing: callers put the axle entry/exit
/// instants on the grid and decide on/off at the step midpoint).
using Rhs = std::function<void(double t, double t_mid, const std::vector<double>& y,
                               std::vector<double>& dy)>;
void rk4_step(const Rhs& f, double t, double dt, std::vector<double>& y) {
  const std::size_t n = y.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), tmp(n);
  const double tm = t + 0.5 * dt;
  f(t, tm, y, k1);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * dt * k1[i];
  f(tm, tm, tmp, k2);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * dt * k2[i];
  f(tm, tm, tmp, k3);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + dt * k3[i];
  f(t + dt, tm, tmp, k4);
  for (std::size_t i = 0; i < n; ++i)
    y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// docs/theory.md §2.2 and §2.3
// ------------------------------------------------------------------------------------------------

TEST_CASE("reference: exact frequencies and Rayleigh coefficients of the seed bridge",
          "[reference]") {
  const SimplySupportedBeam b = seed_beam();
  // sqrt(EJ/μ) = sqrt(3.5e10 · 0.5273 / 28125) = 810.0590 m²/s (docs/theory.md §2.2); the 810.048
  // of the project's first notes was a typo: f_1 = 5.65528 Hz follows from 810.059 (810.048 would
  // give 5.65520 Hz).
  CHECK_DIGITS(std::sqrt(b.flexural_rigidity / b.mass_per_length), 810.059, 6);
  CHECK_DIGITS(b.circular_frequency(1), 35.53316, 7);
  const double f_exact[] = {5.65528, 22.6211, 50.8975, 90.4845, 141.382, 203.590};
  for (int j = 1; j <= 6; ++j)
    CHECK_DIGITS(b.circular_frequency(j) / (2.0 * pi), f_exact[j - 1], 6);
  CHECK_DIGITS(b.mass(), 421875.0, 6);

  // §2.3 table: ζ, α [1/s], β [s], ζ_3, ζ_4 for equal ratios on modes 1 and 2.
  struct Row {
    double zeta, alpha, beta, zeta_3, zeta_4;
  };
  const Row rows[] = {{0.01, 0.568531, 1.125709e-4, 0.01889, 0.03250},
                      {0.02, 1.137061, 2.251418e-4, 0.03778, 0.06500},
                      {0.03, 1.705592, 3.377127e-4, 0.05667, 0.09750},
                      {0.05, 2.842653, 5.628545e-4, 0.09444, 0.16250}};
  for (const Row& r : rows) {
    const RayleighCoefficients c = rayleigh_coefficients(b, 1, r.zeta, 2, r.zeta);
    CHECK_DIGITS(c.alpha, r.alpha, 6);
    CHECK_DIGITS(c.beta, r.beta, 7);
    CHECK_DIGITS(zeta_rayleigh(b, c, 3), r.zeta_3, 4);
    CHECK_DIGITS(zeta_rayleigh(b, c, 4), r.zeta_4, 4);
    CHECK(zeta_rayleigh(b, c, 1) == Approx(r.zeta).epsilon(1e-13));
    CHECK(zeta_rayleigh(b, c, 2) == Approx(r.zeta).epsilon(1e-13));
    // Equal-ratio shortcut α = 2ζω_iω_j/(ω_i + ω_j), β = 2ζ/(ω_i + ω_j).
    const double w1 = b.circular_frequency(1), w2 = b.circular_frequency(2);
    CHECK(c.alpha == Approx(2.0 * r.zeta * w1 * w2 / (w1 + w2)).epsilon(1e-13));
    CHECK(c.beta == Approx(2.0 * r.zeta / (w1 + w2)).epsilon(1e-13));
  }
  // Unequal ratios reproduce both targets.
  const RayleighCoefficients u = rayleigh_coefficients(b, 1, 0.02, 3, 0.05);
  CHECK(zeta_rayleigh(b, u, 1) == Approx(0.02).epsilon(1e-13));
  CHECK(zeta_rayleigh(b, u, 3) == Approx(0.05).epsilon(1e-13));
}

// ------------------------------------------------------------------------------------------------
// Modal SDOF kernels (all damping regimes)
// ------------------------------------------------------------------------------------------------

TEST_CASE("reference: SDOF closed forms in every damping regime", "[reference]") {
  const double w = 50.0;  // [rad/s]
  SECTION("free vibration is continuous across critical damping") {
    for (double tau : {0.0, 0.01, 0.05, 0.3}) {
      const SdofResponse c = sdof_free_vibration(w, 1.0, 1e-3, 0.2, tau);
      for (double z : {1.0 - 1e-9, 1.0 + 1e-9}) {
        const SdofResponse r = sdof_free_vibration(w, z, 1e-3, 0.2, tau);
        CHECK(r.q == Approx(c.q).margin(1e-14));
        CHECK(r.dq == Approx(c.dq).margin(1e-12));
      }
    }
  }
  SECTION("strongly over-damped free vibration equals the two-exponential solution") {
    // ζ = 21.6 is what Rayleigh(3 %, modes 1–2) gives mode 60 of the seed bridge.
    const double z = 21.6, q0 = 2e-9, v0 = -3e-6;
    const double l1 = -w * (z - std::sqrt(z * z - 1.0));
    const double l2 = -w * (z + std::sqrt(z * z - 1.0));
    const double c1 = (v0 - l2 * q0) / (l1 - l2), c2 = (l1 * q0 - v0) / (l1 - l2);
    for (double tau : {0.0, 1e-4, 1e-3, 0.01, 0.1, 1.0, 50.0}) {
      const SdofResponse r = sdof_free_vibration(w, z, q0, v0, tau);
      CHECK(r.q ==
            Approx(c1 * std::exp(l1 * tau) + c2 * std::exp(l2 * tau)).epsilon(1e-9).margin(1e-22));
      CHECK(r.dq == Approx(c1 * l1 * std::exp(l1 * tau) + c2 * l2 * std::exp(l2 * tau))
                        .epsilon(1e-8)
                        .margin(1e-19));
      CHECK(std::isfinite(r.ddq));
    }
    // No overflow for ζωτ ≫ 700.
    const SdofResponse far = sdof_free_vibration(1e5, 50.0, 1.0, 1.0, 10.0);
    CHECK(std::isfinite(far.q));
  }
  SECTION("forced response from rest: initial conditions and derivatives by finite differences") {
    for (double z : {0.0, 0.03, 0.7, 1.0, 2.5, 21.6}) {
      const double f0 = 1.3, wf = 7.0;
      const SdofResponse r0 = sdof_harmonic_from_rest(w, z, f0, wf, 0.0);
      CHECK(r0.q == Approx(0.0).margin(1e-17));
      CHECK(r0.dq == Approx(0.0).margin(1e-15));
      for (double t : {0.013, 0.2, 0.77}) {
        const double h = 1e-6;
        const SdofResponse m = sdof_harmonic_from_rest(w, z, f0, wf, t - h);
        const SdofResponse c = sdof_harmonic_from_rest(w, z, f0, wf, t);
        const SdofResponse p = sdof_harmonic_from_rest(w, z, f0, wf, t + h);
        const double scale_q = f0 / (w * w);
        CHECK((p.q - m.q) / (2 * h) == Approx(c.dq).margin(1e-7 * scale_q * w));
        CHECK((p.dq - m.dq) / (2 * h) == Approx(c.ddq).margin(1e-7 * f0));
        CHECK(c.ddq + 2 * z * w * c.dq + w * w * c.q ==
              Approx(f0 * std::sin(wf * t)).margin(1e-12 * f0));
      }
    }
    // Undamped resonance uses its limit, and agrees with a slightly detuned forcing.
    const SdofResponse res = sdof_harmonic_from_rest(w, 0.0, 1.0, w, 0.3);
    const SdofResponse near = sdof_harmonic_from_rest(w, 0.0, 1.0, w * (1 + 1e-7), 0.3);
    CHECK(res.q == Approx(near.q).epsilon(1e-5));
  }
}

// ------------------------------------------------------------------------------------------------
// docs/theory.md §3.1 — Frýba's moving force
// ------------------------------------------------------------------------------------------------

TEST_CASE("reference: Frýba series reproduces the docs/theory.md §3.1 reference table",
          "[reference]") {
  const SimplySupportedBeam b = seed_beam();
  const double v = 20.0;                                                                  // [m/s]
  const double w_static = b.length * b.length * b.length / (48.0 * b.flexural_rigidity);  // [m/N]
  const RayleighCoefficients ray = rayleigh_coefficients(b, 1, 0.03, 2, 0.03);

  struct Case {
    const char* name;
    ModalDampingRatio zeta;
    double max_w, t_max, x_max, daf, w_exit, max_after;
    double ordinates[8];  // w(L/2, t) at the sample times below; NaN where the table has none
  };
  const double sample_t[8] = {0.1875, 0.3, 0.375, 0.5625, 0.75, 1.0, 1.5, 2.0};
  const Case cases[] = {
      {"zeta = 0",
       constant_damping_ratio(0.0),
       4.166031e-9,
       0.3177,
       6.354,
       1.093492,
       -4.466458e-10,
       6.487050e-10,
       {2.489952e-9, 4.072427e-9, 3.554984e-9, 2.247865e-9, -4.466458e-10, 1.372743e-10,
        -4.933174e-10, -6.082613e-10}},
      {"zeta = 3 % all modes",
       constant_damping_ratio(0.03),
       4.042513e-9,
       0.3212,
       6.424,
       1.061072,
       -1.730512e-10,
       4.875521e-10,
       {2.522983e-9, 3.938468e-9, 3.670602e-9, 2.459841e-9, -1.730512e-10, -7.516988e-11,
        -2.175918e-10, -9.206024e-11}},
      {"zeta = 3 % Rayleigh (modes 1,2)",
       rayleigh_damping_ratio(b, ray),
       4.042333e-9,
       0.3212,
       6.424,
       1.061024,
       -1.731249e-10,
       4.872756e-10,
       {2.522995e-9, 3.938251e-9, 3.670580e-9, 2.459887e-9, -1.731249e-10, -7.502736e-11,
        -2.175929e-10, -9.206023e-11}},
      {"Frýba zeta_j = 3 %/j^2",
       fryba_damping_ratio(0.03),
       4.043537e-9,
       0.3209,
       6.418,
       1.061340,
       -1.722598e-10,
       4.883686e-10,
       {NAN, NAN, NAN, NAN, -1.722598e-10, NAN, NAN, NAN}},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      // 60 modes, P = 1 N, grid Δt = 1e-4 s as in the table; "after exit" over (T, 4 s].
      const FrybaMovingForce f(b, 1.0, v, c.zeta, 60);
      CHECK_DIGITS(f.speed_parameter(), 0.117884, 6);
      CHECK(f.crossing_time() == Approx(0.75).epsilon(1e-15));
      const double T = f.crossing_time();
      double max_w = -1.0, t_max = 0.0, max_after = 0.0;
      for (int k = 0; k <= 40000; ++k) {
        const double t = k * 1e-4;
        const double w = f.deflection_down(b.length / 2, t);
        if (t <= T + 1e-12) {
          if (w > max_w) {
            max_w = w;
            t_max = t;
          }
        } else {
          max_after = std::max(max_after, std::abs(w));
        }
      }
      CHECK_DIGITS(max_w, c.max_w, 7);
      CHECK(t_max == Approx(c.t_max).margin(1e-9));
      CHECK(v * t_max == Approx(c.x_max).margin(1e-9));
      CHECK_DIGITS(max_w / w_static, c.daf, 7);
      CHECK_DIGITS(f.deflection_down(b.length / 2, T), c.w_exit, 7);
      CHECK_DIGITS(max_after, c.max_after, 7);
      for (int k = 0; k < 8; ++k) {
        if (std::isnan(c.ordinates[k])) continue;
        CHECK_DIGITS(f.deflection_down(b.length / 2, sample_t[k]), c.ordinates[k], 7);
      }
      // Upward convenience is the exact negative.
      CHECK(f.deflection_up(b.length / 2, 0.3) == -f.deflection_down(b.length / 2, 0.3));
    }
  }
  SECTION("quasi-static column and exact static midspan deflection") {
    CHECK_DIGITS(w_static, 3.809840e-9, 7);
    CHECK_DIGITS(static_deflection(b, 1.0, b.length / 2, b.length / 2), 3.809840e-9, 7);
    const double qs[8] = {2.619265e-9, 3.596489e-9, 3.809840e-9, 2.619265e-9, 0, 0, 0, 0};
    for (int k = 0; k < 8; ++k) {
      const double x_load = v * sample_t[k];
      const double bb = std::min(x_load, b.length - x_load);
      const double w_qs = x_load <= b.length ? bb * (3 * b.length * b.length - 4 * bb * bb) /
                                                   (48 * b.flexural_rigidity)
                                             : 0.0;  // docs/theory.md §3.1 influence line, P = 1 N
      CHECK(static_deflection(b, 1.0, x_load, b.length / 2) ==
            Approx(w_qs).epsilon(1e-13).margin(1e-25));
      if (qs[k] != 0.0) {
        CHECK_DIGITS(w_qs, qs[k], 7);
      } else {
        CHECK(w_qs == 0.0);
      }
    }
    // The influence line equals the static modal series Σ 2P/(μL ω_j²) φ_j(a) φ_j(x).
    for (double a : {1.0, 4.2, 7.5, 11.0}) {
      for (double x : {2.0, 7.5, 13.0}) {
        double series = 0.0;
        for (int j = 1; j <= 2000; ++j)
          series += 2.0 / (b.mass() * std::pow(b.circular_frequency(j), 2)) * b.mode_shape(j, a) *
                    b.mode_shape(j, x);
        CHECK(series == Approx(static_deflection(b, 1.0, a, x)).epsilon(1e-10));
      }
    }
  }
}

TEST_CASE("reference: Frýba series against its undamped closed form and residual amplitude",
          "[reference]") {
  const SimplySupportedBeam b = seed_beam();
  const FrybaMovingForce f(b, 1.0, 20.0, constant_damping_ratio(0.0), 60);
  double diff = 0.0;
  for (int k = 0; k <= 750; ++k) {
    const double t = k * 1e-3;
    for (double x : {2.0, 7.5, 12.1})
      diff = std::max(diff, std::abs(f.deflection_down(x, t) - f.undamped_closed_form_down(x, t)));
  }
  CHECK(diff < 1e-21);  // [m]; the series itself is ~4e-9 m (measured ≈ 7e-24)

  // Mode 1 alone: the free-vibration amplitude after exit is A_1 (docs/theory.md §3.1:
  // 6.515860e-10 m/N), and the single-mode maximum during the crossing is 4.128731e-9 m/N.
  const FrybaMovingForce f1(b, 1.0, 20.0, constant_damping_ratio(0.0), 1);
  const SdofResponse q = f1.modal_response(1, f1.crossing_time());
  const double amplitude = std::hypot(q.q, q.dq / b.circular_frequency(1));
  CHECK(amplitude == Approx(f1.undamped_residual_amplitude(1)).epsilon(1e-12));
  CHECK_DIGITS(f1.undamped_residual_amplitude(1), 6.515860e-10, 7);
  const double a = f1.speed_parameter();
  CHECK(f1.undamped_residual_amplitude(1) ==
        Approx(2 * f1.reference_deflection() * a * std::abs(std::cos(pi / (2 * a))) / (1 - a * a))
            .epsilon(1e-13));
  double max_w = 0.0, max_after = 0.0;
  for (int k = 0; k <= 40000; ++k) {
    const double t = k * 1e-4;
    const double w = f1.deflection_down(b.length / 2, t);
    if (t <= 0.75)
      max_w = std::max(max_w, w);
    else
      max_after = std::max(max_after, std::abs(w));
  }
  CHECK_DIGITS(max_w, 4.128731e-9, 7);
  CHECK_DIGITS(max_after, 6.515860e-10, 7);
  // Higher modes: the amplitude formula against the modal state at exit, odd and even j.
  for (int j = 2; j <= 5; ++j) {
    const SdofResponse qj = f.modal_response(j, f.crossing_time());
    CHECK(std::hypot(qj.q, qj.dq / b.circular_frequency(j)) ==
          Approx(f.undamped_residual_amplitude(j)).epsilon(1e-9).margin(1e-22));
  }
  // Cancellation speed α = 1/3 (v = 2 f_1 L/3 = 56.55 m/s): no residual vibration of mode 1.
  const double v_cancel = 2.0 * b.circular_frequency(1) / (2 * pi) * b.length / 3.0;
  CHECK_DIGITS(v_cancel, 56.55, 4);
  const FrybaMovingForce fc(b, 1.0, v_cancel, constant_damping_ratio(0.0), 1);
  CHECK(fc.undamped_residual_amplitude(1) < 1e-12 * fc.reference_deflection());
}

// ------------------------------------------------------------------------------------------------
// Modal VBI reference
// ------------------------------------------------------------------------------------------------

TEST_CASE("reference: static axle loads and equilibrium start", "[reference]") {
  const double g = 9.81;
  const std::vector<double> w1 = static_axle_loads(t1_vehicle(), g);
  REQUIRE(w1.size() == 1);
  CHECK_DIGITS(w1[0], 165789.0, 6);
  const std::vector<double> w2 = static_axle_loads(t2_vehicle(), g);
  REQUIRE(w2.size() == 2);
  CHECK_DIGITS(w2[0], 86328.0, 5);
  CHECK_DIGITS(w2[1], 86328.0, 5);
  // Asymmetric half car: W_1 = m_s g a_2/s + m_u1 g, W_2 = m_s g a_1/s + m_u2 g.
  Axle front = t2_axle(), rear = t2_axle();
  rear.unsprung_mass = 1100.0;
  rear.suspension_stiffness = 1.0e6;
  rear.tyre_stiffness = 3.5e6;
  const std::vector<double> wa =
      static_axle_loads(half_car(16200.0, 93000.0, 2.0, 3.5, front, rear), g);
  CHECK(wa[0] == Approx(16200.0 * g * 3.5 / 5.5 + 700.0 * g).epsilon(1e-12));
  CHECK(wa[1] == Approx(16200.0 * g * 2.0 / 5.5 + 1100.0 * g).epsilon(1e-12));
  // Three axles on a pitching body (statically indeterminate): forces and moments balance.
  RigidBodyVehicle tri;
  tri.body_mass = 20000.0;
  tri.pitch_inertia = 1.5e5;
  tri.has_pitch = true;
  tri.axles = {t2_axle(), t2_axle(), t2_axle()};
  tri.axles[0].offset = 3.0;
  tri.axles[1].offset = -1.0;
  tri.axles[2].offset = -2.3;
  tri.axles[2].suspension_stiffness = 7.5e5;
  const std::vector<double> wt = static_axle_loads(tri, g);
  const double sum = wt[0] + wt[1] + wt[2];
  CHECK(sum == Approx((20000.0 + 3 * 700.0) * g).epsilon(1e-12));
  double moment = 0.0;
  for (int i = 0; i < 3; ++i) moment += tri.axles[i].offset * (wt[i] - 700.0 * g);
  CHECK(moment == Approx(0.0).margin(1e-9 * sum));

  // A vehicle on the approach road, smooth, stays at rest until its front axle enters at t = 0.5 s.
  ModalVbiProblem p;
  p.beam = seed_beam();
  p.n_modes = 5;
  p.vehicle = t2_vehicle();
  p.speed = 20.0;
  p.front_axle_start = -10.0;
  const ModalVbiHistory h = solve_modal_vbi(p, time_grid(0.01, 60));
  for (std::size_t k = 0; k < h.time.size(); ++k) {
    if (h.time[k] <= 0.5) {
      CHECK(h.body_acceleration[k] == 0.0);
      CHECK(h.axle_displacement[0][k] == 0.0);
      CHECK(h.contact_force[0][k] == h.static_axle_load[0]);
      CHECK(h.midspan_displacement[k] == 0.0);
    }
  }
  CHECK(h.midspan_displacement.back() < -1e-5);  // and then the bridge deflects (upward +)
}

TEST_CASE("reference: modal VBI with a vanishing vehicle mass is Frýba's moving force",
          "[reference]") {
  const SimplySupportedBeam b = seed_beam();
  const double v = 20.0;
  const double eps = 1e-6;  // vehicle masses, stiffnesses and dampings × eps: same frequencies
  const int n_modes = 20;
  const std::vector<double> times = time_grid(1e-3, 1500);

  SECTION("quarter car T1, Rayleigh 3 %, front axle at x = 0") {
    const RayleighCoefficients ray = rayleigh_coefficients(b, 1, 0.03, 2, 0.03);
    ModalVbiProblem p;
    p.beam = b;
    p.n_modes = n_modes;
    p.damping_ratio = rayleigh_damping_ratio(b, ray);
    p.vehicle = scaled(t1_vehicle(), eps);
    p.speed = v;
    const ModalVbiHistory h = solve_modal_vbi(p, times);
    const double W = h.static_axle_load[0];
    CHECK(W == Approx(eps * 165789.0).epsilon(1e-12));
    const FrybaMovingForce f(b, W, v, p.damping_ratio, n_modes);
    std::vector<double> ref(times.size()), force_error(times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
      ref[k] = f.deflection_up(b.length / 2, times[k]);
      force_error[k] = h.contact_force[0][k] / W - 1.0;
    }
    CHECK(relative_difference(h.midspan_displacement, ref) < 1e-6);  // measured ≈ 2e-7
    CHECK(max_abs(force_error) < 1e-6);                              // measured ≈ 1e-7
  }
  SECTION("half car T2, undamped, starting on the approach (x_0 = -3 m)") {
    ModalVbiProblem p;
    p.beam = b;
    p.n_modes = n_modes;
    p.vehicle = scaled(t2_vehicle(), eps);
    p.speed = v;
    p.front_axle_start = -3.0;
    const ModalVbiHistory h = solve_modal_vbi(p, times);
    const FrybaMovingForce f(b, 1.0, v, constant_damping_ratio(0.0), n_modes);
    const double t_front = 3.0 / v, t_rear = (3.0 + 5.5) / v;  // entry instants [s]
    std::vector<double> ref(times.size());
    for (std::size_t k = 0; k < times.size(); ++k)
      ref[k] = h.static_axle_load[0] * f.deflection_up(b.length / 2, times[k] - t_front) +
               h.static_axle_load[1] * f.deflection_up(b.length / 2, times[k] - t_rear);
    CHECK(relative_difference(h.midspan_displacement, ref) < 1e-6);
    for (std::size_t i = 0; i < 2; ++i) {
      double e = 0.0;
      for (double P : h.contact_force[i])
        e = std::max(e, std::abs(P / h.static_axle_load[i] - 1.0));
      CHECK(e < 1e-6);
    }
  }
}

TEST_CASE("reference: Yang–Lin–Yau closed form vs the coupled one-mode modal solution",
          "[reference]") {
  const SimplySupportedBeam b = seed_beam();
  const double v = 20.0;
  const std::vector<double> times = time_grid(1e-3, 750);  // the crossing, 0 ≤ t ≤ L/v

  SECTION("spectral lines (docs/theory.md §3.3)") {
    const YangLinYauLines l = yang_lin_yau_lines(b, 1000.0, 1e5, v);
    CHECK_DIGITS(l.driving_frequency, 1.3333, 5);
    CHECK_DIGITS(l.bridge_minus_frequency, 4.9886, 5);
    CHECK_DIGITS(l.bridge_plus_frequency, 6.3219, 5);
    CHECK_DIGITS(l.vehicle_frequency, 1.5915, 5);
    CHECK_DIGITS(l.vehicle, 4.386e-3, 4);
    CHECK_DIGITS(l.driving, 4.396e-3, 4);
    CHECK_DIGITS(l.bridge_minus, 2.451e-4, 4);
    CHECK_DIGITS(l.bridge_plus, 2.351e-4, 4);
    // The contact displacement is Frýba's first mode under P = m_v g (upward).
    const FrybaMovingForce f(b, 1000.0 * 9.81, v, constant_damping_ratio(0.0), 1);
    for (double t : {0.1, 0.33, 0.7}) {
      const YangLinYauResponse r = yang_lin_yau_closed_form(b, 1000.0, 1e5, v, t);
      CHECK(r.contact_displacement == Approx(f.deflection_up(v * t, t)).epsilon(1e-12));
    }
  }
  // Coupled sprung mass (rigid contact, Biggs' model) on one undamped mode vs the closed form,
  // which neglects the vehicle's inertia force on the beam. The difference is that feedback, linear
  // in m_v. Measured max |Δy''|/max |y''| over the crossing: 5.98e-4 (m_v = 1000 kg), 6.0e-7 (1
  // kg). The project's first notes quoted 0.27 % "≈ m_v/(μL) = 0.24 %"; this model gives
  // 0.060 % (docs/theory.md §3.3), consistent instead with the relative dynamic contact force
  // max|y''|/g = 3.9e-4 (0.27 % is not reproduced: the setting behind it is not stated). The bound
  // checked is 0.3 % plus the linear scaling.
  for (double m_v : {1000.0, 1.0}) {
    SECTION("sprung mass m_v = " + std::to_string(m_v) + " kg, k_v/m_v = 100 1/s²") {
      ModalVbiProblem p;
      p.beam = b;
      p.n_modes = 1;
      p.vehicle = sprung_mass(m_v, 100.0 * m_v);
      p.speed = v;
      const ModalVbiHistory h = solve_modal_vbi(p, times);
      std::vector<double> ref(times.size());
      for (std::size_t k = 0; k < times.size(); ++k)
        ref[k] = yang_lin_yau_closed_form(b, m_v, 100.0 * m_v, v, times[k]).vehicle_acceleration;
      const double d = relative_difference(h.body_acceleration, ref);
      INFO("max |modal − closed form| / max |closed form| = " << d);
      if (m_v == 1000.0) {
        CHECK(d < 3.0e-3);
        CHECK(d == Approx(5.98e-4).epsilon(0.01));
      } else {
        CHECK(d < 1e-5);
        CHECK(d == Approx(6.0e-7).epsilon(0.02));  // 1000 × smaller: the feedback is linear in m_v
      }
    }
  }
}

TEST_CASE("reference: modal VBI reproduces the docs/theory.md §3.3 T1/T2 table", "[reference]") {
  // The table's lost header, as reconstructed here (all rows match to every printed digit):
  //   columns: min w(L/2) [m] (upward +, i.e. maximum downward deflection) with its time [s] |
  //            max |y_s''| body bounce | max |y_u1''| (front) axle | max |y_u2''| rear axle |
  //            max |θ''| pitch [rad/s²];
  //   N = 20 exact modes; "ζ = 3 %" = Rayleigh damping matched to 3 % on modes 1 and 2 (the
  //   constant-3 % interpretation gives −6.693825e-4 for T1, which does not match);
  //   front axle at x = 0 at t = 0, vehicle in static equilibrium, beam at rest; v = 20 m/s;
  //   sampled on a 1 ms grid from t = 0 while any axle is on the span, t ≤ (L + s)/v
  //   (T1: 0.75 s, T2: 1.025 s; extending the record to 2 s changes nothing, stopping T2 at 0.75 s
  //   changes the body and pitch columns).
  const SimplySupportedBeam b = seed_beam();
  const RayleighCoefficients ray = rayleigh_coefficients(b, 1, 0.03, 2, 0.03);
  struct Row {
    const char* name;
    bool half;
    bool damped;
    double w_min, t_min, body, axle_1, axle_2, pitch;
  };
  const Row rows[] = {
      {"T1 quarter, zeta = 0", false, false, -6.896685e-4, 0.3180, 1.87417e-2, 1.44453e-1, 0, 0},
      {"T1 quarter, zeta = 3 %", false, true, -6.693520e-4, 0.3210, 1.82812e-2, 1.07582e-1, 0, 0},
      {"T2 half, zeta = 0", true, false, -5.497297e-4, 0.4750, 2.21397e-2, 5.60225e-2, 6.47359e-2,
       7.21856e-3},
      {"T2 half, zeta = 3 %", true, true, -5.413117e-4, 0.4680, 2.20794e-2, 5.40941e-2, 6.24071e-2,
       7.19371e-3},
  };
  for (const Row& r : rows) {
    SECTION(r.name) {
      ModalVbiProblem p;
      p.beam = b;
      p.n_modes = 20;
      p.damping_ratio = r.damped ? rayleigh_damping_ratio(b, ray) : constant_damping_ratio(0.0);
      p.vehicle = r.half ? t2_vehicle() : t1_vehicle();
      p.speed = 20.0;
      p.front_axle_start = 0.0;
      p.gravity = 9.81;
      const int n_ms = r.half ? 1025 : 750;  // (L + s)/v in ms
      const ModalVbiHistory h = solve_modal_vbi(p, time_grid(1e-3, n_ms));
      for (double W : h.static_axle_load) CHECK_DIGITS(W, r.half ? 86328.0 : 165789.0, 6);
      std::size_t k_min = 0;
      for (std::size_t k = 0; k < h.time.size(); ++k)
        if (h.midspan_displacement[k] < h.midspan_displacement[k_min]) k_min = k;
      CHECK_DIGITS(h.midspan_displacement[k_min], r.w_min, 7);
      CHECK(h.time[k_min] == Approx(r.t_min).margin(1e-9));
      CHECK_DIGITS(max_abs(h.body_acceleration), r.body, 6);
      CHECK_DIGITS(max_abs(h.axle_acceleration[0]), r.axle_1, 6);
      if (r.half) {
        CHECK_DIGITS(max_abs(h.axle_acceleration[1]), r.axle_2, 6);
        CHECK_DIGITS(max_abs(h.pitch_acceleration), r.pitch, 6);
      } else if (!r.damped) {
        // T1 DAF ≈ 1.092 (docs/theory.md §3.3).
        const double w_static = 165789.0 * std::pow(b.length, 3) / (48.0 * b.flexural_rigidity);
        CHECK_DIGITS(-h.midspan_displacement[k_min] / w_static, 1.092, 4);
      }
    }
  }
}

TEST_CASE("reference: modal VBI against an independent fixed-step RK4 of the same equations",
          "[reference]") {
  const SimplySupportedBeam b = seed_beam();
  const double L = b.length, v = 20.0, g = 9.81, mL2 = b.modal_mass();
  const double dt = 2e-5;  // [s]; entry/exit instants below are multiples of it
  const int n_out = 1000;  // 1 ms output over 1 s

  SECTION("Biggs: damped sprung mass on one damped mode (convective term in the dashpot)") {
    const double m = 5000.0, k = 2.0e5, c = 8.0e3, zeta = 0.02, w1 = b.circular_frequency(1);
    ModalVbiProblem p;
    p.beam = b;
    p.n_modes = 1;
    p.damping_ratio = constant_damping_ratio(zeta);
    p.vehicle = sprung_mass(m, k, c);
    p.speed = v;
    const ModalVbiHistory h = solve_modal_vbi(p, time_grid(1e-3, n_out));
    // y = [q, q', y_v, y_v'], upward.
    const Rhs f = [&](double t, double t_mid, const std::vector<double>& y,
                      std::vector<double>& d) {
      const double x = v * t, x_mid = v * t_mid;
      const bool on = x_mid > 0 && x_mid < L;
      const double s = std::sin(pi * x / L), co = std::cos(pi * x / L) * pi / L;
      const double wc = on ? y[0] * s : 0.0, dwc = on ? y[1] * s + v * y[0] * co : 0.0;
      const double spring = k * (y[2] - wc) + c * (y[3] - dwc);
      const double P = m * g - spring;
      d[0] = y[1];
      d[1] = (on ? -P * s / mL2 : 0.0) - 2 * zeta * w1 * y[1] - w1 * w1 * y[0];
      d[2] = y[3];
      d[3] = -spring / m;
    };
    std::vector<double> y(4, 0.0), d(4);
    std::vector<double> acc{0.0}, force{m * g}, wmid{0.0};
    const int per_out = 50;  // 1 ms / dt
    for (int n = 0; n < n_out * per_out; ++n) {
      const double t = n * dt;
      rk4_step(f, t, dt, y);
      if ((n + 1) % per_out == 0) {
        const double te = (n + 1) * dt;
        f(te, te - 0.5 * dt, y, d);
        acc.push_back(d[3]);
        force.push_back(m * d[3] + m * g);  // P = m g + m y''  (Newton on the sprung mass)
        wmid.push_back(y[0]);
      }
    }
    CHECK(relative_difference(h.body_acceleration, acc) < 1e-7);
    CHECK(relative_difference(h.midspan_displacement, wmid) < 1e-7);
    std::vector<double> dyn(force.size()), dyn_ref(force.size());
    for (std::size_t i = 0; i < force.size(); ++i) {
      dyn[i] = h.contact_force[0][i] - m * g;
      dyn_ref[i] = force[i] - m * g;
    }
    CHECK(relative_difference(dyn, dyn_ref) < 1e-6);
  }
  SECTION("quarter car with tyre damping on a sinusoidal profile, two modes, from the approach") {
    const double ms = 16200, mu = 700, ks = 4e5, cs = 1e4, kt = 1.75e6, ct = 3e3;
    const double amp = 2e-3, lambda = 3.0, x0 = -2.0, zeta = 0.01;  // entry at 0.1 s, exit 0.85 s
    const auto r = [&](double x) { return amp * std::sin(2 * pi * x / lambda); };
    const auto dr = [&](double x) { return amp * 2 * pi / lambda * std::cos(2 * pi * x / lambda); };
    ModalVbiProblem p;
    p.beam = b;
    p.n_modes = 2;
    p.damping_ratio = constant_damping_ratio(zeta);
    p.vehicle = quarter_car(ms, mu, ks, cs, kt, ct);
    p.speed = v;
    p.front_axle_start = x0;
    p.road = {r, dr};
    const ModalVbiHistory h = solve_modal_vbi(p, time_grid(1e-3, n_out));
    const double W = (ms + mu) * g;
    // y = [q1, q2, q1', q2', y_s, y_u, y_s', y_u'].
    const Rhs f = [&](double t, double t_mid, const std::vector<double>& y,
                      std::vector<double>& d) {
      const double x = x0 + v * t, x_mid = x0 + v * t_mid;
      const bool on = x_mid > 0 && x_mid < L;
      double wc = 0, dwc = 0;
      for (int j = 0; j < 2; ++j) {
        if (!on) break;
        const double kj = (j + 1) * pi / L;
        wc += y[j] * std::sin(kj * x);
        dwc += y[2 + j] * std::sin(kj * x) + v * y[j] * kj * std::cos(kj * x);
      }
      const double fs = ks * (y[4] - y[5]) + cs * (y[6] - y[7]);
      const double ft = kt * (y[5] - wc - r(x)) + ct * (y[7] - dwc - v * dr(x));
      const double P = W - ft;
      for (int j = 0; j < 2; ++j) {
        const double wj = b.circular_frequency(j + 1);
        d[j] = y[2 + j];
        d[2 + j] = (on ? -P * std::sin((j + 1) * pi * x / L) / mL2 : 0.0) -
                   2 * zeta * wj * y[2 + j] - wj * wj * y[j];
      }
      d[4] = y[6];
      d[5] = y[7];
      d[6] = -fs / ms;
      d[7] = (fs - ft) / mu;
    };
    // Static equilibrium on the profile at rest: springs unstretched, both masses at r(x0).
    std::vector<double> y{0, 0, 0, 0, r(x0), r(x0), 0, 0}, d(8);
    std::vector<double> body{0}, axle{0}, force{0}, wmid{0};
    f(0.0, 0.5 * dt, y, d);
    body[0] = d[6];
    axle[0] = d[7];
    force[0] = -(kt * (y[5] - r(x0)) + ct * (y[7] - v * dr(x0)));
    const int per_out = 50;
    for (int n = 0; n < n_out * per_out; ++n) {
      const double t = n * dt;
      rk4_step(f, t, dt, y);
      if ((n + 1) % per_out == 0) {
        const double te = (n + 1) * dt;
        f(te, te - 0.5 * dt, y, d);
        const double x = x0 + v * te;
        const bool on = (x - 0.5 * v * dt) > 0 && (x - 0.5 * v * dt) < L;
        double wc = 0, dwc = 0;
        for (int j = 0; j < 2 && on; ++j) {
          const double kj = (j + 1) * pi / L;
          wc += y[j] * std::sin(kj * x);
          dwc += y[2 + j] * std::sin(kj * x) + v * y[j] * kj * std::cos(kj * x);
        }
        body.push_back(d[6]);
        axle.push_back(d[7]);
        force.push_back(-(kt * (y[5] - wc - r(x)) + ct * (y[7] - dwc - v * dr(x))));
        wmid.push_back(y[0]);  // φ_1(L/2) = 1, φ_2(L/2) = 0
      }
    }
    CHECK(h.body_displacement[0] == Approx(r(x0)).epsilon(1e-12));
    CHECK(h.axle_displacement[0][0] == Approx(r(x0)).epsilon(1e-12));
    CHECK(relative_difference(h.body_acceleration, body) < 1e-6);
    CHECK(relative_difference(h.axle_acceleration[0], axle) < 1e-6);
    CHECK(relative_difference(h.midspan_displacement, wmid) < 1e-6);
    std::vector<double> dyn(force.size());
    for (std::size_t i = 0; i < force.size(); ++i) dyn[i] = h.contact_force[0][i] - W;
    CHECK(relative_difference(dyn, force) < 1e-6);
  }
}

TEST_CASE("reference: rigid-road harmonic steady state with tyre damping and profile slope",
          "[reference]") {
  // The vehicle never reaches the bridge (x_0 = −1000 m): it rides the rigid road over
  // r = a sin(2πx/λ); after the start-up transient the response is the harmonic steady state
  // Y = (K − ω²M + iωC)⁻¹ F, ω = 2πv/λ, an exact frequency-domain solution.
  using cd = std::complex<double>;
  const double v = 20.0, amp = 5e-3, lambda = 10.0, x0 = -1000.0, om = 2 * pi * v / lambda;
  const auto r = [&](double x) { return amp * std::sin(2 * pi * x / lambda); };
  const auto dr = [&](double x) { return amp * 2 * pi / lambda * std::cos(2 * pi * x / lambda); };
  // Profile seen by the vehicle: r = Im(amp e^{i(k x0 + ω t)}).
  const cd R = amp * std::exp(cd(0, 2 * pi * x0 / lambda));
  const std::vector<double> times = time_grid(0.005, 5000);  // 25 s; compare over the last 2 s
  ModalVbiProblem p;
  p.beam = seed_beam();
  p.n_modes = 2;
  p.speed = v;
  p.front_axle_start = x0;
  p.road = {r, dr};

  SECTION("quarter car with tyre damping") {
    const double ms = 16200, mu = 700, ks = 4e5, cs = 4e4, kt = 1.75e6, ct = 5e3;
    p.vehicle = quarter_car(ms, mu, ks, cs, kt, ct);
    const ModalVbiHistory h = solve_modal_vbi(p, times);
    const cd a11 = ks - om * om * ms + cd(0, om * cs), a12 = -(ks + cd(0, om * cs));
    const cd a22 = ks + kt - om * om * mu + cd(0, om * (cs + ct));
    const cd fu = (kt + cd(0, om * ct)) * R;
    const cd det = a11 * a22 - a12 * a12;
    const cd Ys = -a12 * fu / det, Yu = a11 * fu / det;
    const cd Pd = -(kt + cd(0, om * ct)) * (Yu - R);  // P − W
    double e_body = 0, e_axle = 0, e_force = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (times[k] < 23.0) continue;
      const cd e = std::exp(cd(0, om * times[k]));
      e_body = std::max(e_body, std::abs(h.body_acceleration[k] - (-om * om * Ys * e).imag()));
      e_axle = std::max(e_axle, std::abs(h.axle_acceleration[0][k] - (-om * om * Yu * e).imag()));
      e_force = std::max(e_force,
                         std::abs(h.contact_force[0][k] - h.static_axle_load[0] - (Pd * e).imag()));
    }
    CHECK(e_body < 1e-6 * om * om * std::abs(Ys));
    CHECK(e_axle < 1e-6 * om * om * std::abs(Yu));
    CHECK(e_force < 1e-6 * std::abs(Pd));
  }
  SECTION("sprung mass with a dashpot on the contact point (rigid tyre)") {
    const double m = 1000, k = 1e5, c = 4e3;
    p.vehicle = sprung_mass(m, k, c);
    const ModalVbiHistory h = solve_modal_vbi(p, times);
    const cd Y = (k + cd(0, om * c)) * R / (k - om * om * m + cd(0, om * c));
    double e = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      if (times[i] < 23.0) continue;
      const cd ex = std::exp(cd(0, om * times[i]));
      e = std::max(e, std::abs(h.body_acceleration[i] - (-om * om * Y * ex).imag()));
      CHECK(std::isnan(h.axle_acceleration[0][i]));
      CHECK(h.contact_force[0][i] == Approx(m * 9.81 + m * h.body_acceleration[i]).epsilon(1e-9));
    }
    CHECK(e < 1e-6 * om * om * std::abs(Y));
  }
}

TEST_CASE("reference: modal convergence N = 20 vs 40 and solver independence (docs/theory.md §3.3)",
          "[reference][long]") {
  // docs/theory.md §3.3: T1, ζ = 0, relative (max|diff|/max|ref|) over the crossing 0 ≤ t ≤ L/v:
  // w 1.6e-5, y_s'' 2.5e-5, y_u'' 2.8e-4; the bridge midspan acceleration is not converged (14 %).
  const SimplySupportedBeam b = seed_beam();
  const std::vector<double> times = time_grid(1e-3, 750);
  ModalVbiProblem p;
  p.beam = b;
  p.vehicle = t1_vehicle();
  p.speed = 20.0;
  p.n_modes = 20;
  const ModalVbiHistory h20 = solve_modal_vbi(p, times);
  p.n_modes = 40;
  const ModalVbiHistory h40 = solve_modal_vbi(p, times);
  const double dw = relative_difference(h20.midspan_displacement, h40.midspan_displacement);
  const double ds = relative_difference(h20.body_acceleration, h40.body_acceleration);
  const double du = relative_difference(h20.axle_acceleration[0], h40.axle_acceleration[0]);
  const double da = relative_difference(h20.midspan_acceleration, h40.midspan_acceleration);
  INFO("w " << dw << ", y_s'' " << ds << ", y_u'' " << du << ", a_mid " << da);
  CHECK_DIGITS(dw, 1.6e-5, 2);
  CHECK_DIGITS(ds, 2.5e-5, 2);
  CHECK_DIGITS(du, 2.8e-4, 2);
  CHECK(da > 0.1);  // measured 0.12 over the crossing (0.15 up to 1.025 s)

  // Tighter tolerance and the other CVODE method agree with the default to ≪ the table digits.
  p.n_modes = 20;
  ModalVbiOptions tight;
  tight.relative_tolerance = 1e-13;
  tight.method = OdeMethod::adams;
  const ModalVbiHistory ht = solve_modal_vbi(p, times, tight);
  CHECK(relative_difference(h20.midspan_displacement, ht.midspan_displacement) < 1e-8);
  CHECK(relative_difference(h20.body_acceleration, ht.body_acceleration) < 1e-8);
  CHECK(relative_difference(h20.axle_acceleration[0], ht.axle_acceleration[0]) < 1e-7);
}
