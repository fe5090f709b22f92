// Frýba's moving constant force on a simply supported Euler–Bernoulli beam, by exact modal series.
//
// Independent reference for the FE code (docs/theory.md §3.1): it shares no code with include/vbi
// and is header-only so that it can be used from any validation case (`#include
// "common/fryba_series.hpp"`).
//
// Governing equation (Frýba 1972, *Vibration of Solids and Structures under Moving Loads*, ch. 1;
// w DOWNWARD positive, as in Frýba):
//   EJ w'''' + μ w_tt + (modal damping) = P δ(x − v t)  for 0 ≤ t ≤ T = L/v,  0 afterwards,
//   w(x,t) = Σ_j q_j(t) sin(jπx/L),
//   q_j'' + 2 ζ_j ω_j q_j' + ω_j² q_j = (2P/(μL)) sin(jΩt),  Ω = πv/L,  q_j(0) = q_j'(0) = 0.
// Each modal SDOF is solved in closed form for any ζ_j ≥ 0 (under-, critically and over-damped: a
// Rayleigh damping matched on modes 1 and 2 makes the high modes over-damped), during the crossing
// and in free vibration after the force has left the span.
#pragma once

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vbi::reference {

/// π to double precision (std::numbers is C++20).
inline constexpr double pi = 3.14159265358979323846;

/// Uniform simply supported Euler–Bernoulli beam and its exact (sine) modes, docs/theory.md §2.2.
struct SimplySupportedBeam {
  double length = 0.0;             ///< L [m]
  double flexural_rigidity = 0.0;  ///< EJ [N m²]
  double mass_per_length = 0.0;    ///< μ [kg/m]

  /// ω_j = (jπ/L)² sqrt(EJ/μ) [rad/s], j ≥ 1.
  double circular_frequency(int j) const {
    const double k = j * pi / length;
    return k * k * std::sqrt(flexural_rigidity / mass_per_length);
  }
  /// Mode shape φ_j(x) = sin(jπx/L) [-] (unit amplitude; defined, smoothly, also outside [0, L]).
  double mode_shape(int j, double x) const { return std::sin(j * pi * x / length); }
  /// Slope φ_j'(x) = (jπ/L) cos(jπx/L) [1/m].
  double mode_slope(int j, double x) const {
    return (j * pi / length) * std::cos(j * pi * x / length);
  }
  /// Modal mass of every sine mode, ∫ μ φ_j² dx = μL/2 [kg].
  double modal_mass() const { return 0.5 * mass_per_length * length; }
  /// Total mass μL [kg].
  double mass() const { return mass_per_length * length; }
};

/// Modal damping ratio ζ_j [-] as a function of the mode number j ≥ 1.
using ModalDampingRatio = std::function<double(int)>;

/// The same ratio ζ [-] on every mode.
inline ModalDampingRatio constant_damping_ratio(double zeta) {
  return [zeta](int) { return zeta; };
}

/// Frýba's mass-proportional damping 2μω_b w_t: ζ_j = ω_b/ω_j = ζ_1/j² (docs/theory.md §3.1).
inline ModalDampingRatio fryba_damping_ratio(double zeta_1) {
  return [zeta_1](int j) { return zeta_1 / (double(j) * double(j)); };
}

/// ζ_j [-] from a table: zeta[j − 1] for mode j; modes beyond the table throw std::out_of_range.
inline ModalDampingRatio tabulated_damping_ratio(std::vector<double> zeta) {
  return [zeta = std::move(zeta)](int j) { return zeta.at(static_cast<std::size_t>(j - 1)); };
}

/// Rayleigh damping C = α M + β K (docs/theory.md §2.3).
struct RayleighCoefficients {
  double alpha = 0.0;  ///< mass coefficient α [1/s]
  double beta = 0.0;   ///< stiffness coefficient β [s]

  /// ζ(ω) = α/(2ω) + βω/2 [-] for a mode of circular frequency ω [rad/s].
  double damping_ratio(double omega) const { return alpha / (2.0 * omega) + 0.5 * beta * omega; }
};

/// α, β that give ratio ζ_i at ω_i and ζ_j at ω_j [rad/s] (docs/theory.md §2.3):
/// [α; β] = 2 ω_i ω_j/(ω_j² − ω_i²) · [ω_j  −ω_i; −1/ω_j  1/ω_i] · [ζ_i; ζ_j].
inline RayleighCoefficients rayleigh_coefficients(double omega_i, double zeta_i, double omega_j,
                                                  double zeta_j) {
  if (!(omega_i > 0.0) || !(omega_j > 0.0) || omega_i == omega_j)
    throw std::invalid_argument(
        "rayleigh_coefficients: need two distinct positive frequencies, got " +
        std::to_string(omega_i) + " and " + std::to_string(omega_j));
  const double f = 2.0 * omega_i * omega_j / (omega_j * omega_j - omega_i * omega_i);
  return {f * (omega_j * zeta_i - omega_i * zeta_j), f * (-zeta_i / omega_j + zeta_j / omega_i)};
}

/// Rayleigh α, β matched on beam modes i and j (1-based) with ratios ζ_i, ζ_j.
inline RayleighCoefficients rayleigh_coefficients(const SimplySupportedBeam& beam, int mode_i,
                                                  double zeta_i, int mode_j, double zeta_j) {
  return rayleigh_coefficients(beam.circular_frequency(mode_i), zeta_i,
                               beam.circular_frequency(mode_j), zeta_j);
}

/// ζ_j of beam mode j under Rayleigh damping: α/(2ω_j) + βω_j/2 [-] (> 1 for high modes).
inline double zeta_rayleigh(const SimplySupportedBeam& beam, const RayleighCoefficients& rayleigh,
                            int j) {
  return rayleigh.damping_ratio(beam.circular_frequency(j));
}

/// ζ_j as a ModalDampingRatio for Rayleigh damping on `beam`.
inline ModalDampingRatio rayleigh_damping_ratio(const SimplySupportedBeam& beam,
                                                const RayleighCoefficients& rayleigh) {
  return [beam, rayleigh](int j) { return zeta_rayleigh(beam, rayleigh, j); };
}

/// Displacement, velocity and acceleration of one oscillator (or one generalised coordinate).
struct SdofResponse {
  double q = 0.0;    ///< displacement [m] (generalised: beam modal amplitude)
  double dq = 0.0;   ///< velocity [m/s]
  double ddq = 0.0;  ///< acceleration [m/s²]
};

namespace detail {

/// Kernels of q'' + 2ζωq' + ω²q = 0: cc(τ) = e^{−ζωτ}·{cos ω_d τ | 1 | cosh hτ} and the impulse
/// response g(τ) = e^{−ζωτ}·{sin(ω_d τ)/ω_d | τ | sinh(hτ)/h}, for ζ < 1, = 1, > 1. For strongly
/// over-damped modes cosh/sinh would overflow, so they are written as the two real exponentials
/// with the slow root ω/(ζ + sqrt(ζ² − 1)) computed without cancellation.
inline void free_kernels(double omega, double zeta, double tau, double& cc, double& g) {
  const double a = zeta * omega;
  if (zeta < 1.0) {
    const double wd = omega * std::sqrt((1.0 - zeta) * (1.0 + zeta));
    const double e = std::exp(-a * tau);
    const double x = wd * tau;
    cc = e * std::cos(x);
    g = e * (x == 0.0 ? tau : std::sin(x) / wd);
  } else if (zeta == 1.0) {
    const double e = std::exp(-a * tau);
    cc = e;
    g = e * tau;
  } else {
    const double root = std::sqrt((zeta - 1.0) * (zeta + 1.0));
    const double h = omega * root;
    const double x = h * tau;
    if (x < 1.0) {  // small hτ: the exponential form would cancel in g
      const double e = std::exp(-a * tau);
      cc = e * std::cosh(x);
      g = e * (x == 0.0 ? tau : std::sinh(x) / h);
    } else {
      const double slow = std::exp(-omega / (zeta + root) * tau);  // e^{−(a−h)τ}
      const double fast = std::exp(-(a + h) * tau);
      cc = 0.5 * (slow + fast);
      g = (slow - fast) / (2.0 * h);
    }
  }
}

}  // namespace detail

/// Free vibration of q'' + 2ζωq' + ω²q = 0 from q(0) = q0 [m], q'(0) = dq0 [m/s], at time τ ≥ 0
/// [s]; ω [rad/s] > 0, any ζ ≥ 0 [-]. With g the impulse response: q = q0 (g' + 2ζω g) + dq0 g.
inline SdofResponse sdof_free_vibration(double omega, double zeta, double q0, double dq0,
                                        double tau) {
  double cc = 0.0;
  double g = 0.0;
  detail::free_kernels(omega, zeta, tau, cc, g);
  const double a = zeta * omega;
  SdofResponse r;
  r.q = q0 * (cc + a * g) + dq0 * g;
  r.dq = -omega * omega * q0 * g + dq0 * (cc - a * g);
  r.ddq = -2.0 * a * r.dq - omega * omega * r.q;
  return r;
}

/// Response from rest of q'' + 2ζωq' + ω²q = f0 sin(ω_f t), t ≥ 0 [s]; f0 [m/s²], ω, ω_f [rad/s].
/// Steady part A sin ω_f t + B cos ω_f t (docs/theory.md §3.1: A = f0(ω² − ω_f²)/Δ, B = −2 f0 ζ ω
/// ω_f/Δ, Δ = (ω² − ω_f²)² + (2ζωω_f)²) plus the free vibration that cancels it at t = 0; the
/// undamped resonance ω_f = ω uses its limit f0/(2ω²)(sin ωt − ωt cos ωt).
inline SdofResponse sdof_harmonic_from_rest(double omega, double zeta, double f0,
                                            double forcing_omega, double t) {
  const double wf = forcing_omega;
  const double d = omega * omega - wf * wf;
  const double c = 2.0 * zeta * omega * wf;
  const double delta = d * d + c * c;
  SdofResponse r;
  if (delta <= 1e-24 * omega * omega * omega * omega) {  // undamped resonance
    const double s = std::sin(omega * t);
    const double co = std::cos(omega * t);
    const double k = f0 / (2.0 * omega * omega);
    r.q = k * (s - omega * t * co);
    r.dq = k * omega * omega * t * s;
    r.ddq = f0 * std::sin(wf * t) - omega * omega * r.q;
    return r;
  }
  const double A = f0 * d / delta;
  const double B = -f0 * c / delta;
  const double s = std::sin(wf * t);
  const double co = std::cos(wf * t);
  const SdofResponse h = sdof_free_vibration(omega, zeta, -B, -A * wf, t);
  r.q = A * s + B * co + h.q;
  r.dq = wf * (A * co - B * s) + h.dq;
  r.ddq = -wf * wf * (A * s + B * co) + h.ddq;
  return r;
}

/// Beam response at one point: deflection [m], velocity [m/s], acceleration [m/s²], all in the sign
/// convention named by the function that returned it.
struct BeamPointResponse {
  double displacement = 0.0;  ///< [m]
  double velocity = 0.0;      ///< [m/s]
  double acceleration = 0.0;  ///< [m/s²]
};

/// Static deflection [m] (DOWNWARD positive) at x [m] of a simply supported beam under a point
/// force P [N] (downward) at x_load [m]: P b x (L² − b² − x²)/(6 L EJ) for x ≤ x_load, b = L −
/// x_load, mirrored otherwise. At midspan this is the quasi-static influence line of docs/theory.md
/// §3.1, w_qs = P b (3L² − 4b²)/(48 EJ), b = min(x_load, L − x_load); zero if the load is off the
/// span.
inline double static_deflection(const SimplySupportedBeam& beam, double force, double x_load,
                                double x) {
  const double L = beam.length;
  if (x_load < 0.0 || x_load > L || x < 0.0 || x > L) return 0.0;
  if (x > x_load) {  // mirror so that the point lies left of the load
    x = L - x;
    x_load = L - x_load;
  }
  const double b = L - x_load;
  return force * b * x * (L * L - b * b - x * x) / (6.0 * L * beam.flexural_rigidity);
}

/// Frýba's constant force P moving at constant speed v across a simply supported beam that is at
/// rest and undeformed when the force enters at x = 0, t = 0 (docs/theory.md §3.1). The force acts
/// for 0 ≤ t ≤ T = L/v; afterwards the beam vibrates freely. Modal damping ratio ζ_j per mode, any
/// ζ_j ≥ 0. Results truncated to `n_modes` sine modes.
class FrybaMovingForce {
 public:
  /// beam; force P [N] (acting downward); speed v [m/s] > 0; ζ_j [-] for j = 1..n_modes.
  FrybaMovingForce(const SimplySupportedBeam& beam, double force, double speed,
                   const ModalDampingRatio& zeta, int n_modes)
      : beam_(beam), force_(force), speed_(speed), n_modes_(n_modes) {
    if (!(beam.length > 0.0) || !(beam.flexural_rigidity > 0.0) || !(beam.mass_per_length > 0.0))
      throw std::invalid_argument(
          "FrybaMovingForce: beam length, EJ and mass per length must be > 0");
    if (!(speed > 0.0))
      throw std::invalid_argument("FrybaMovingForce: speed must be > 0, got " +
                                  std::to_string(speed));
    if (n_modes < 1)
      throw std::invalid_argument("FrybaMovingForce: n_modes must be >= 1, got " +
                                  std::to_string(n_modes));
    zeta_.reserve(n_modes);
    for (int j = 1; j <= n_modes; ++j) {
      const double z = zeta ? zeta(j) : 0.0;
      if (!(z >= 0.0))
        throw std::invalid_argument("FrybaMovingForce: damping ratio of mode " + std::to_string(j) +
                                    " must be >= 0, got " + std::to_string(z));
      zeta_.push_back(z);
    }
  }

  const SimplySupportedBeam& beam() const { return beam_; }
  int n_modes() const { return n_modes_; }
  double force() const { return force_; }  ///< P [N]
  double speed() const { return speed_; }  ///< v [m/s]
  /// ζ_j [-] used for mode j (1-based).
  double damping_ratio(int j) const { return zeta_.at(static_cast<std::size_t>(j - 1)); }
  /// T = L/v [s], the time at which the force leaves the span.
  double crossing_time() const { return beam_.length / speed_; }
  /// Driving circular frequency Ω = πv/L [rad/s].
  double driving_frequency() const { return pi * speed_ / beam_.length; }
  /// Speed parameter α = Ω/ω_1 = v/(2 f_1 L) [-].
  double speed_parameter() const { return driving_frequency() / beam_.circular_frequency(1); }
  /// Frýba's reference deflection v_0 = 2 P L³/(π⁴ EJ) [m] (≈ P L³/(48.7 EJ)).
  double reference_deflection() const {
    const double L = beam_.length;
    return 2.0 * force_ * L * L * L / (pi * pi * pi * pi * beam_.flexural_rigidity);
  }

  /// Modal coordinate q_j(t) and its derivatives (DOWNWARD positive) for mode j ≥ 1 at t [s];
  /// zero for t ≤ 0; 1 ≤ j ≤ n_modes (for other j give ζ_j explicitly: modal_response_zeta).
  SdofResponse modal_response(int j, double t) const {
    return modal_response_zeta(j, damping_ratio(j), t);
  }

  /// As modal_response, with an explicit ζ_j [-].
  SdofResponse modal_response_zeta(int j, double zeta, double t) const {
    if (t <= 0.0) return {};
    const double omega = beam_.circular_frequency(j);
    const double f0 = 2.0 * force_ / beam_.mass();  // 2P/(μL) [m/s²]
    const double wf = j * driving_frequency();
    const double T = crossing_time();
    if (t <= T) return sdof_harmonic_from_rest(omega, zeta, f0, wf, t);
    const SdofResponse exit = sdof_harmonic_from_rest(omega, zeta, f0, wf, T);
    return sdof_free_vibration(omega, zeta, exit.q, exit.dq, t - T);
  }

  /// w, w_t, w_tt at x [m], t [s], DOWNWARD positive (Frýba's convention), summed over n_modes.
  /// The acceleration converges slowly with n_modes under a point force (docs/theory.md §3.1
  /// caveat). At t = T the force is taken as still acting (left limit of the acceleration).
  BeamPointResponse response_down(double x, double t) const {
    BeamPointResponse r;
    for (int j = 1; j <= n_modes_; ++j) {
      const double phi = beam_.mode_shape(j, x);
      if (phi == 0.0) continue;
      const SdofResponse m = modal_response(j, t);
      r.displacement += m.q * phi;
      r.velocity += m.dq * phi;
      r.acceleration += m.ddq * phi;
    }
    return r;
  }

  /// Same, UPWARD positive (the convention of the FE code and of docs/theory.md §1.1).
  BeamPointResponse response_up(double x, double t) const {
    const BeamPointResponse d = response_down(x, t);
    return {-d.displacement, -d.velocity, -d.acceleration};
  }

  /// Deflection w(x,t) [m], DOWNWARD positive.
  double deflection_down(double x, double t) const { return response_down(x, t).displacement; }
  /// Deflection w(x,t) [m], UPWARD positive.
  double deflection_up(double x, double t) const { return -deflection_down(x, t); }

  /// Undamped amplitude [m] of the free vibration of modal coordinate q_j after the force has left
  /// (docs/theory.md §3.1): A_j = 2 v_0 α/(j³ (j² − α²)) · |cos(ω_j T/2)| (j odd), |sin(ω_j T/2)|
  /// (j even). Independent of damping_ratio(): it is the ζ = 0 closed form.
  double undamped_residual_amplitude(int j) const {
    const double a = speed_parameter();
    const double half = 0.5 * beam_.circular_frequency(j) * crossing_time();
    const double trig = (j % 2 == 1) ? std::cos(half) : std::sin(half);
    return 2.0 * reference_deflection() * a /
           (double(j) * j * j * std::abs(double(j) * j - a * a)) * std::abs(trig);
  }

  /// Undamped closed form w(x,t) for 0 ≤ t ≤ T (docs/theory.md §3.1), DOWNWARD positive [m]:
  /// v_0 Σ_j sin(jπx/L)/(j²(j² − α²)) [sin(jΩt) − (α/j) sin(ω_j t)]. An independent check of the
  /// damped machinery at ζ = 0.
  double undamped_closed_form_down(double x, double t) const {
    const double a = speed_parameter();
    const double W = driving_frequency();
    double w = 0.0;
    for (int j = 1; j <= n_modes_; ++j) {
      const double jj = double(j) * j;
      w += beam_.mode_shape(j, x) / (jj * (jj - a * a)) *
           (std::sin(j * W * t) - a / j * std::sin(beam_.circular_frequency(j) * t));
    }
    return reference_deflection() * w;
  }

 private:
  SimplySupportedBeam beam_;
  double force_;
  double speed_;
  int n_modes_;
  std::vector<double> zeta_;
};

}  // namespace vbi::reference
