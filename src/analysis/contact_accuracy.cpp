#include "vbi/analysis/contact_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

double wilson_kink_overshoot(double theta, double omega_dt) {
  // The single-DOF model in units of the step (Δt = 1, m = 1, k = Ω², ΔV = 1): at rest on a path
  // w(t) = max(0, t − t0), the kink at a phase t0 − 1 in [0, 1) of the second step. The reported
  // force is k (u − w) at the end of each step; the exact response's amplitude is m ω ΔV = Ω.
  const double k = omega_dt * omega_dt;
  const double tau = theta;
  const double a0 = 6.0 / (tau * tau), a2 = 6.0 / tau;
  const double a4 = a0 / theta, a5 = -a2 / theta, a6 = 1.0 - 3.0 / theta;
  // Past the first few steps the overshoot has decayed (ρ∞ < 1) or a resolved mode has run two
  // periods; 80 steps hold a slow mode's first peak (π/2 over ω: Ω = 0.05 at the seed's tyres
  // peaks at step 31), and the check runs before every crossing.
  const int n_steps = static_cast<int>(std::min(80.0, 16.0 + 4.0 * M_PI / omega_dt));
  constexpr int n_phases = 16;
  double largest = 0.0;
  for (int p = 0; p < n_phases; ++p) {
    const double t0 = 1.0 + static_cast<double>(p) / n_phases;
    const auto path = [t0](double t) { return std::max(0.0, t - t0); };
    double u = 0.0, v = 0.0, a = 0.0;
    for (int i = 0; i < n_steps; ++i) {
      const double t = i;
      // Equilibrium at t + τ (the load and the path there), then the linear-acceleration update.
      const double u_tau = (k * path(t + tau) + a0 * u + a2 * v + 2.0 * a) / (k + a0);
      const double a_next = a4 * (u_tau - u) + a5 * v + a6 * a;
      const double v_next = v + 0.5 * (a_next + a);
      const double u_next = u + v + (a_next + 2.0 * a) / 6.0;
      u = u_next;
      v = v_next;
      a = a_next;
      largest = std::max(largest, std::abs(k * (u - path(t + 1.0))));
    }
  }
  return largest / omega_dt;
}

double deck_entry_kink_speed(const Scenario& s, const Traffic& traffic, double end_time) {
  double weight = 0.0;  // [N]
  for (double w : traffic.static_wheel_loads()) weight += w;
  double longest = 0.0;  // [m]
  for (double span : s.beam.span_lengths) longest = std::max(longest, span);
  double factor = 1.0;  // the smallest EJ factor
  for (const DamageRange& d : s.beam.damage) factor = std::min(factor, d.stiffness_factor);
  for (double f : s.beam.stiffness_profile.factor) factor = std::min(factor, f);
  const double ej = s.beam.youngs_modulus * s.beam.second_moment_of_area * factor;
  const double slope = weight * longest * longest / (16.0 * ej);  // [rad]
  // The fastest speed of any vehicle on its way (sampled: a speed profile may peak inside).
  double fastest = 0.0;  // [m/s]
  constexpr int n_samples = 64;
  for (int k = 0; k < traffic.n_vehicles(); ++k)
    for (int i = 0; i <= n_samples; ++i)
      fastest = std::max(fastest, std::abs(traffic.motion(k).velocity(end_time * i / n_samples)));
  return fastest * slope;
}

namespace {

/// `x` > 0 cut down to two significant digits (a step that is still within the bound).
double two_digits_down(double x) {
  const double scale = std::pow(10.0, 1.0 - std::floor(std::log10(x)));
  return std::floor(x * scale) / scale;
}

/// The force excess of wheel `w` at step `dt` [N] (0 where Wilson-θ does not overshoot).
double force_excess(double theta, double omega, double mass, double kink_speed, double dt) {
  const double r = wilson_kink_overshoot(theta, omega * dt);
  return std::max(0.0, r - 1.0) * mass * omega * kink_speed;
}

}  // namespace

ContactResolution contact_resolution(const Scenario& s, const Traffic& traffic, double end_time) {
  ContactResolution worst;
  const auto* wilson = std::get_if<WilsonOptions>(&s.solver.integrator);
  if (wilson == nullptr) return worst;
  const double dt = s.solver.dt;
  const double kink_speed = deck_entry_kink_speed(s, traffic, end_time);
  double worst_ratio = 1.0;
  for (int w = 0; w < traffic.n_wheels(); ++w) {
    const TrafficWheel& wheel = traffic.wheel(w);
    const double mass = traffic.vehicle(wheel.vehicle).axle(wheel.axle).unsprung_mass;
    const double omega = std::sqrt(wheel.tyre_stiffness / mass);
    const double excess = force_excess(wilson->theta, omega, mass, kink_speed, dt);
    if (!(excess > worst_ratio * wheel.static_load)) continue;
    worst_ratio = excess / wheel.static_load;
    worst.wheel = w;
    worst.omega_dt = omega * dt;
    worst.force_error = excess;
    worst.static_load = wheel.static_load;
    // The largest step within the bound, by bisection in log Δt (the excess grows with Δt).
    double good = dt, bad = dt;
    while (force_excess(wilson->theta, omega, mass, kink_speed, good) > wheel.static_load &&
           good > 1e-12)
      good *= 0.5;
    for (int i = 0; i < 40; ++i) {
      const double mid = std::sqrt(good * bad);
      (force_excess(wilson->theta, omega, mass, kink_speed, mid) > wheel.static_load ? bad : good) =
          mid;
    }
    worst.largest_step = two_digits_down(good);
  }
  return worst;
}

void check_contact_resolved(const Scenario& s, const Traffic& traffic, double end_time) {
  const ContactResolution r = contact_resolution(s, traffic, end_time);
  if (r.wheel < 0) return;
  const TrafficWheel& wheel = traffic.wheel(r.wheel);
  const std::string which = (traffic.n_vehicles() > 1
                                 ? "vehicle " + std::to_string(wheel.vehicle + 1) + ", "
                                 : std::string()) +
                            "axle " + std::to_string(wheel.axle + 1);
  throw SpecError(
      "solver.dt", format_number(s.solver.dt),
      "Wilson-theta does not resolve the tyre of " + which + " (k_t = " +
          format_number(wheel.tyre_stiffness) + " N/m, omega dt = " +
          format_number(std::round(r.omega_dt * 100) / 100) +
          "): its contact force can be off by about " + format_number(std::round(r.force_error)) +
          " N, more than the axle's static load of " + format_number(std::round(r.static_load)) +
          " N (docs/theory.md §4.11); dt <= " + format_number(r.largest_step) +
          " s resolves it, or solver.integrator = newmark");
}

}  // namespace vbi
