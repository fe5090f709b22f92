// Independent modal-superposition reference for vehicle–bridge interaction (docs/theory.md §1.1,
// §3.2).
//
// A rigid-body vehicle on n axles (quarter car, half car with pitch, or any n-axle rigid body)
// crosses a simply supported Euler–Bernoulli beam represented by N exact sine modes. The coupled
// first-order system is integrated by SUNDIALS CVODE at tight tolerance. It shares no code with the
// FE code (include/vbi), is header-only, and writes its own vehicle equations from docs/theory.md
// §1.1:
//
//   conventions: vertical displacements UPWARD positive; vehicle DOFs measured from static
//   equilibrium on a rigid flat road; beam starts at rest, undeformed; the front axle is at x_0 at
//   t = 0 and moves at constant speed v; axle i is at x_i = x_0 + v t − (d_front − d_i).
//
//   suspension force  Fs_i = k_si (y_s + d_i θ − y_ui) + c_si (y_s' + d_i θ' − y_ui')
//   tyre force        Ft_i = k_ti (y_ui − w_i − r_i) + c_ti (y_ui' − ẇ_i − v r'(x_i))
//   m_s y_s'' = −Σ Fs_i ,  I_s θ'' = −Σ d_i Fs_i ,  m_ui y_ui'' = Fs_i − Ft_i
//   contact force (on the beam, DOWNWARD, compression positive)  P_i = W_i − Ft_i
//   beam  (μL/2)(q_j'' + 2ζ_j ω_j q_j' + ω_j² q_j) = −Σ_{i on bridge} P_i φ_j(x_i),  w = Σ q_j φ_j
//   w_i = w(x_i, t), ẇ_i = Σ_j (q_j' φ_j(x_i) + v q_j φ_j'(x_i))   (the convective term v ∂w/∂x)
//
// An axle off the span (x_i < 0 or x_i > L) rides on the rigid road: w_i = ẇ_i = 0. A "rigid tyre"
// axle (k_t = ∞, m_u = 0) connects the suspension directly to the contact point — Biggs' sprung
// mass (1964, ch. 8) and the Yang–Lin–Yau (2004) vehicle: Fs_i = k_si (y_s + d_i θ − w_i − r_i) +
// …, P_i = W_i − Fs_i. Static axle loads W_i follow from the static equilibrium of the vehicle on a
// rigid road (for two axles W_1 = m_s g a_2/s + m_u1 g, W_2 = m_s g a_1/s + m_u2 g).
//
// The right-hand side is discontinuous when an axle enters or leaves the span, so the integration
// is restarted (CVodeReInit) at every such instant and the set of axles on the span is held fixed
// within each smooth piece.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "fryba_series.hpp"

namespace vbi::reference {

/// One axle: its unsprung mass, suspension to the body and tyre to the road.
struct Axle {
  double offset = 0.0;                ///< d_i [m], signed distance from the body CoG, + forward
  double unsprung_mass = 0.0;         ///< m_u [kg]
  double suspension_stiffness = 0.0;  ///< k_s [N/m]
  double suspension_damping = 0.0;    ///< c_s [N s/m]
  /// k_t [N/m]; +infinity makes the tyre rigid: no axle DOF, the suspension acts on the contact
  /// point directly (then unsprung_mass must be 0 and tyre_damping is ignored).
  double tyre_stiffness = std::numeric_limits<double>::infinity();
  double tyre_damping = 0.0;  ///< c_t [N s/m]; brings the convective term v ∂w/∂x into ẇ_i

  bool rigid_tyre() const { return std::isinf(tyre_stiffness); }
};

/// Rigid body (bounce, optionally pitch) on any number of axles.
struct RigidBodyVehicle {
  double body_mass = 0.0;      ///< m_s [kg]
  double pitch_inertia = 0.0;  ///< I_s [kg m²] about the CoG; used only if has_pitch
  bool has_pitch = false;      ///< pitch DOF θ (nose up +), needs ≥ 2 axles; else bounce only
  std::vector<Axle> axles;     ///< any order; the front axle is the one with the largest offset
};

/// Quarter car (docs/theory.md §1.1): body m_s [kg] on one axle m_u [kg]; k_s [N/m], c_s [N s/m],
/// k_t [N/m], c_t [N s/m]. No pitch.
inline RigidBodyVehicle quarter_car(double body_mass, double unsprung_mass,
                                    double suspension_stiffness, double suspension_damping,
                                    double tyre_stiffness, double tyre_damping = 0.0) {
  RigidBodyVehicle v;
  v.body_mass = body_mass;
  v.axles.push_back(
      {0.0, unsprung_mass, suspension_stiffness, suspension_damping, tyre_stiffness, tyre_damping});
  return v;
}

/// Half car (docs/theory.md §1.1): body m_s [kg], pitch inertia I_s [kg m²]; front axle a_1 [m]
/// ahead of the CoG, rear axle a_2 [m] behind it (the axles' offsets are overwritten with +a_1,
/// −a_2).
inline RigidBodyVehicle half_car(double body_mass, double pitch_inertia, double a_1, double a_2,
                                 Axle front, Axle rear) {
  RigidBodyVehicle v;
  v.body_mass = body_mass;
  v.pitch_inertia = pitch_inertia;
  v.has_pitch = true;
  front.offset = a_1;
  rear.offset = -a_2;
  v.axles = {front, rear};
  return v;
}

/// Single-DOF sprung mass m_v [kg] on a spring k_v [N/m] and dashpot c_v [N s/m] acting directly
/// on the contact point (Biggs 1964; Yang, Lin & Yau 2004). No unsprung mass, rigid tyre.
inline RigidBodyVehicle sprung_mass(double mass, double stiffness, double damping = 0.0) {
  RigidBodyVehicle v;
  v.body_mass = mass;
  Axle a;
  a.suspension_stiffness = stiffness;
  a.suspension_damping = damping;
  v.axles.push_back(a);
  return v;
}

/// Road elevation r(x) [m] (UPWARD positive) and slope r'(x) [-]; both empty = smooth road. The
/// slope is needed whenever a damper acts on the contact point (tyre damping or a rigid-tyre axle
/// with suspension damping), because its velocity contains v r'(x).
struct RoadProfile {
  std::function<double(double)> elevation;  ///< r(x) [m]
  std::function<double(double)> slope;      ///< r'(x) [-]
};

/// The coupled problem.
struct ModalVbiProblem {
  SimplySupportedBeam beam;
  int n_modes = 20;                 ///< number of exact sine modes N of the beam
  ModalDampingRatio damping_ratio;  ///< ζ_j [-] (empty = undamped); any ζ_j ≥ 0
  RigidBodyVehicle vehicle;
  double speed = 0.0;             ///< v [m/s] > 0, constant
  double front_axle_start = 0.0;  ///< x_0 [m], front-axle position at t = 0 (< 0: approach)
  RoadProfile road;
  double gravity = 9.81;  ///< g [m/s²]
  /// If true and the road is not smooth, the vehicle starts in static equilibrium on the profile
  /// heights under its axles at t = 0 (at rest); otherwise it starts at the flat-road equilibrium.
  bool start_in_profile_equilibrium = true;
};

enum class OdeMethod { bdf, adams };

/// Integration settings. Defaults give ≈ 1e-9 relative accuracy on displacements.
struct ModalVbiOptions {
  double relative_tolerance = 1e-11;  ///< CVODE rtol [-]
  /// CVODE atol on displacement-like states [m or rad]; 0 = rtol × (Σ W_i) L³/(48 EJ).
  double absolute_tolerance_displacement = 0.0;
  /// CVODE atol on velocity-like states [m/s or rad/s]; 0 = (displacement atol) × ω_1.
  double absolute_tolerance_velocity = 0.0;
  OdeMethod method = OdeMethod::bdf;  ///< BDF (Newton, dense direct) or Adams (same linear solver)
  long max_steps = 50'000'000;        ///< CVODE mxstep over one smooth piece
};

/// Histories at the requested output times. Per-axle vectors are indexed [axle][sample] in the
/// order of RigidBodyVehicle::axles.
struct ModalVbiHistory {
  std::vector<double> time;                  ///< [s]
  std::vector<double> midspan_displacement;  ///< w(L/2, t), UPWARD positive [m]
  std::vector<double> midspan_velocity;      ///< [m/s]
  /// [m/s²] from the modal accelerations; converges slowly with N under axle point loads.
  std::vector<double> midspan_acceleration;
  std::vector<double> body_displacement;   ///< y_s from static equilibrium, upward [m]
  std::vector<double> body_acceleration;   ///< y_s'' [m/s²]
  std::vector<double> pitch;               ///< θ, nose up + [rad] (0 without pitch)
  std::vector<double> pitch_acceleration;  ///< θ'' [rad/s²]
  /// y_ui [m]; for a rigid-tyre axle the contact-point height w_i + r_i.
  std::vector<std::vector<double>> axle_displacement;
  /// y_ui'' [m/s²]; NaN for a rigid-tyre axle (it has no axle DOF).
  std::vector<std::vector<double>> axle_acceleration;
  /// P_i = W_i − Ft_i, force of the tyre on the road/beam, compression positive [N].
  std::vector<std::vector<double>> contact_force;
  /// Beam deflection under the axle w(x_i, t), upward [m] (0 off the span).
  std::vector<std::vector<double>> contact_displacement;
  /// Modal coordinates q_j [m], indexed [sample][j − 1] (upward positive).
  std::vector<std::vector<double>> modal_displacement;
  std::vector<double> static_axle_load;  ///< W_i [N]
  long n_steps = 0;                      ///< total CVODE steps
};

namespace detail {

struct CvodeMemoryDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using CvodeMemoryPtr = std::unique_ptr<void, CvodeMemoryDeleter>;

inline void check_cvode(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("modal VBI reference: ") + what + " failed with flag " +
                             std::to_string(flag) + " (" + CVodeGetReturnFlagName(flag) + ")");
}

/// Quantities derived from one evaluation of the equations of motion.
struct ModalVbiRates {
  std::vector<double> contact_force;         ///< P_i [N]
  std::vector<double> contact_displacement;  ///< w_i [m]
  std::vector<double> contact_height;        ///< w_i + r_i [m]
};

/// The equations of motion in first-order form. State y = [q (N), q' (N), z (n_v), z' (n_v)] with
/// z = [y_s, θ (if pitch), y_u of every flexible-tyre axle].
class ModalVbiModel {
 public:
  explicit ModalVbiModel(const ModalVbiProblem& p) : p_(p) {
    const auto& veh = p.vehicle;
    const double inf = std::numeric_limits<double>::infinity();
    if (!(p.beam.length > 0.0) || !(p.beam.flexural_rigidity > 0.0) ||
        !(p.beam.mass_per_length > 0.0))
      throw std::invalid_argument(
          "modal VBI reference: beam length, EJ and mass per length must be > 0");
    if (p.n_modes < 1)
      throw std::invalid_argument("modal VBI reference: n_modes must be >= 1, got " +
                                  std::to_string(p.n_modes));
    if (!(p.speed > 0.0))
      throw std::invalid_argument("modal VBI reference: speed must be > 0, got " +
                                  std::to_string(p.speed));
    if (veh.axles.empty()) throw std::invalid_argument("modal VBI reference: vehicle has no axles");
    if (!(veh.body_mass > 0.0))
      throw std::invalid_argument("modal VBI reference: body mass must be > 0");
    if (veh.has_pitch && !(veh.pitch_inertia > 0.0))
      throw std::invalid_argument("modal VBI reference: pitch inertia must be > 0 with pitch");
    n_ = p.n_modes;
    omega_.resize(n_);
    zeta_.resize(n_);
    for (int j = 1; j <= n_; ++j) {
      omega_[j - 1] = p.beam.circular_frequency(j);
      zeta_[j - 1] = p.damping_ratio ? p.damping_ratio(j) : 0.0;
      if (!(zeta_[j - 1] >= 0.0))
        throw std::invalid_argument("modal VBI reference: damping ratio of mode " +
                                    std::to_string(j) + " must be >= 0");
    }
    n_body_ = veh.has_pitch ? 2 : 1;
    n_v_ = n_body_;
    front_offset_ = -inf;
    bool needs_slope = false;
    for (std::size_t i = 0; i < veh.axles.size(); ++i) {
      const Axle& a = veh.axles[i];
      front_offset_ = std::max(front_offset_, a.offset);
      if (a.rigid_tyre()) {
        if (a.unsprung_mass != 0.0)
          throw std::invalid_argument("modal VBI reference: axle " + std::to_string(i) +
                                      " has a rigid tyre and must then have unsprung_mass = 0");
        axle_dof_.push_back(-1);
        needs_slope = needs_slope || a.suspension_damping != 0.0;
      } else {
        if (!(a.unsprung_mass > 0.0) || !(a.tyre_stiffness > 0.0))
          throw std::invalid_argument("modal VBI reference: axle " + std::to_string(i) +
                                      " needs unsprung_mass > 0 and tyre_stiffness > 0");
        axle_dof_.push_back(n_v_++);
        needs_slope = needs_slope || a.tyre_damping != 0.0;
      }
    }
    if (p.road.elevation && !p.road.slope && needs_slope)
      throw std::invalid_argument(
          "modal VBI reference: a road elevation with contact damping needs road.slope too");
    compute_statics();
  }

  int n_modes() const { return n_; }
  int n_vehicle_dofs() const { return n_v_; }
  int n_state() const { return 2 * n_ + 2 * n_v_; }
  std::size_t n_axles() const { return p_.vehicle.axles.size(); }
  const std::vector<double>& static_axle_load() const { return w_static_; }
  const ModalVbiProblem& problem() const { return p_; }
  int axle_dof(std::size_t i) const { return axle_dof_[i]; }
  double circular_frequency(int j) const { return omega_[j - 1]; }

  /// Position x_i(t) [m] of axle i.
  double axle_position(std::size_t i, double t) const {
    return p_.front_axle_start + p_.speed * t - (front_offset_ - p_.vehicle.axles[i].offset);
  }

  /// Instants in (t_begin, t_end) [s] at which an axle enters (x_i = 0) or leaves (x_i = L).
  std::vector<double> events(double t_begin, double t_end) const {
    std::vector<double> e;
    for (std::size_t i = 0; i < n_axles(); ++i) {
      const double x0 = axle_position(i, 0.0);
      for (double edge : {0.0, p_.beam.length}) {
        const double t = (edge - x0) / p_.speed;
        if (t > t_begin && t < t_end) e.push_back(t);
      }
    }
    std::sort(e.begin(), e.end());
    return e;
  }

  /// Which axles are on the span in a smooth piece, decided at its midpoint t_mid [s].
  std::vector<char> on_span(double t_mid) const {
    std::vector<char> on(n_axles());
    for (std::size_t i = 0; i < n_axles(); ++i) {
      const double x = axle_position(i, t_mid);
      on[i] = (x > 0.0 && x < p_.beam.length) ? 1 : 0;
    }
    return on;
  }

  /// Initial state at t = 0: beam at rest undeformed; vehicle at rest in static equilibrium.
  std::vector<double> initial_state() const {
    std::vector<double> y(static_cast<std::size_t>(n_state()), 0.0);
    if (p_.road.elevation && p_.start_in_profile_equilibrium) {
      // Extra static deflection from the profile heights under the axles: K_static z = f_road.
      Eigen::VectorXd f = Eigen::VectorXd::Zero(n_v_);
      for (std::size_t i = 0; i < n_axles(); ++i) {
        const Axle& a = p_.vehicle.axles[i];
        const double r = p_.road.elevation(axle_position(i, 0.0));
        if (axle_dof_[i] >= 0) {
          f(axle_dof_[i]) += a.tyre_stiffness * r;
        } else {
          f(0) += a.suspension_stiffness * r;
          if (n_body_ == 2) f(1) += a.suspension_stiffness * a.offset * r;
        }
      }
      const Eigen::VectorXd z = static_lu_.solve(f);
      for (int k = 0; k < n_v_; ++k) y[static_cast<std::size_t>(2 * n_ + k)] = z(k);
    }
    return y;
  }

  /// ẏ = f(t, y) for the smooth piece with axles `on`. If `homogeneous`, the static axle loads and
  /// road terms are dropped: the system is linear, ẏ = A(t) y + b(t), and this returns A(t) y (used
  /// for an exact Jacobian). `out`, if given, receives the contact quantities.
  void rates(double t, const double* y, double* ydot, const std::vector<char>& on, bool homogeneous,
             ModalVbiRates* out = nullptr) const {
    const int n = n_;
    const double* q = y;
    const double* dq = y + n;
    const double* z = y + 2 * n;
    const double* dz = y + 2 * n + n_v_;
    double* ddq = ydot + n;
    double* ddz = ydot + 2 * n + n_v_;
    for (int k = 0; k < n; ++k) {
      ydot[k] = dq[k];
      ddq[k] = 0.0;  // generalised force accumulated first
    }
    for (int k = 0; k < n_v_; ++k) {
      ydot[2 * n + k] = dz[k];
      ddz[k] = 0.0;
    }
    const double v = p_.speed;
    const double L = p_.beam.length;
    const double theta = n_body_ == 2 ? z[1] : 0.0;
    const double dtheta = n_body_ == 2 ? dz[1] : 0.0;
    if (out) {
      out->contact_force.assign(n_axles(), 0.0);
      out->contact_displacement.assign(n_axles(), 0.0);
      out->contact_height.assign(n_axles(), 0.0);
    }
    for (std::size_t i = 0; i < n_axles(); ++i) {
      const Axle& a = p_.vehicle.axles[i];
      const double x = axle_position(i, t);
      double w = 0.0;
      double dw = 0.0;
      // sin(jπx/L), cos(jπx/L) by the rotation recurrence (error ~ j·eps, no trig per mode).
      const double s1 = std::sin(pi * x / L);
      const double c1 = std::cos(pi * x / L);
      if (on[i]) {
        double s = s1;
        double c = c1;
        for (int j = 1; j <= n; ++j) {
          w += q[j - 1] * s;
          // material derivative along the moving contact: ∂w/∂t + v ∂w/∂x
          dw += dq[j - 1] * s + v * q[j - 1] * (j * pi / L) * c;
          const double s_next = s * c1 + c * s1;
          c = c * c1 - s * s1;
          s = s_next;
        }
      }
      double r = 0.0;
      double dr = 0.0;
      if (!homogeneous && p_.road.elevation) {
        r = p_.road.elevation(x);
        dr = p_.road.slope ? v * p_.road.slope(x) : 0.0;
      }
      const double yb = z[0] + a.offset * theta;  // body point above the axle
      const double dyb = dz[0] + a.offset * dtheta;
      double fs = 0.0;     // suspension force, tension (body pulled down) positive
      double force = 0.0;  // P_i − W_i
      const int k = axle_dof_[i];
      if (k >= 0) {
        fs = a.suspension_stiffness * (yb - z[k]) + a.suspension_damping * (dyb - dz[k]);
        const double ft = a.tyre_stiffness * (z[k] - w - r) + a.tyre_damping * (dz[k] - dw - dr);
        ddz[k] += (fs - ft) / a.unsprung_mass;
        force = -ft;
      } else {
        fs = a.suspension_stiffness * (yb - w - r) + a.suspension_damping * (dyb - dw - dr);
        force = -fs;
      }
      ddz[0] -= fs / p_.vehicle.body_mass;
      if (n_body_ == 2) ddz[1] -= a.offset * fs / p_.vehicle.pitch_inertia;
      const double contact = (homogeneous ? 0.0 : w_static_[i]) + force;
      if (on[i]) {
        double s = s1;
        double c = c1;
        for (int j = 1; j <= n; ++j) {
          ddq[j - 1] -= contact * s;
          const double s_next = s * c1 + c * s1;
          c = c * c1 - s * s1;
          s = s_next;
        }
      }
      if (out) {
        out->contact_force[i] = contact;
        out->contact_displacement[i] = w;
        out->contact_height[i] = w + r;
      }
    }
    const double modal_mass = p_.beam.modal_mass();
    for (int j = 0; j < n; ++j)
      ddq[j] =
          ddq[j] / modal_mass - 2.0 * zeta_[j] * omega_[j] * dq[j] - omega_[j] * omega_[j] * q[j];
  }

 private:
  // Static equilibrium of the vehicle on a rigid flat road under gravity: K_static z = −g m, where
  // K_static holds the suspension springs (body point to axle, or to the ground for a rigid tyre)
  // and the tyre springs. The static axle load is the resulting tyre (or rigid-contact) force.
  void compute_statics() {
    const auto& veh = p_.vehicle;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n_v_, n_v_);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n_v_);
    f(0) = -p_.gravity * veh.body_mass;
    for (std::size_t i = 0; i < n_axles(); ++i) {
      const Axle& a = veh.axles[i];
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n_v_);  // suspension elongation per DOF
      e(0) = 1.0;
      if (n_body_ == 2) e(1) = a.offset;
      if (axle_dof_[i] >= 0) {
        e(axle_dof_[i]) = -1.0;
        K(axle_dof_[i], axle_dof_[i]) += a.tyre_stiffness;
        f(axle_dof_[i]) = -p_.gravity * a.unsprung_mass;
      }
      K += a.suspension_stiffness * e * e.transpose();
    }
    static_lu_ = Eigen::FullPivLU<Eigen::MatrixXd>(K);
    if (!static_lu_.isInvertible())
      throw std::invalid_argument(
          "modal VBI reference: the vehicle has no unique static equilibrium (check stiffnesses, "
          "and that a pitching body has >= 2 axles at distinct offsets)");
    const Eigen::VectorXd u = static_lu_.solve(f);
    w_static_.resize(n_axles());
    for (std::size_t i = 0; i < n_axles(); ++i) {
      const Axle& a = veh.axles[i];
      const double yb = u(0) + (n_body_ == 2 ? a.offset * u(1) : 0.0);
      w_static_[i] =
          axle_dof_[i] >= 0 ? -a.tyre_stiffness * u(axle_dof_[i]) : -a.suspension_stiffness * yb;
    }
  }

  ModalVbiProblem p_;
  int n_ = 0;
  int n_body_ = 1;
  int n_v_ = 1;
  double front_offset_ = 0.0;
  std::vector<double> omega_;
  std::vector<double> zeta_;
  std::vector<int> axle_dof_;
  std::vector<double> w_static_;
  Eigen::FullPivLU<Eigen::MatrixXd> static_lu_;
};

/// What the CVODE callbacks see.
struct CvodeUserData {
  const ModalVbiModel* model = nullptr;
  const std::vector<char>* on = nullptr;
  std::exception_ptr error;  // exceptions must not cross the C callback boundary
};

inline int modal_vbi_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CvodeUserData*>(user_data);
  try {
    data->model->rates(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), *data->on, false);
    return 0;
  } catch (...) {
    data->error = std::current_exception();
    return -1;
  }
}

// The system is linear in y, so column k of the Jacobian is exactly A(t) e_k.
inline int modal_vbi_jacobian(sunrealtype t, N_Vector, N_Vector, SUNMatrix J, void* user_data,
                              N_Vector, N_Vector, N_Vector) {
  auto* data = static_cast<CvodeUserData*>(user_data);
  try {
    const int n = data->model->n_state();
    std::vector<double> e(static_cast<std::size_t>(n), 0.0);
    for (int k = 0; k < n; ++k) {
      e[static_cast<std::size_t>(k)] = 1.0;
      data->model->rates(t, e.data(), SUNDenseMatrix_Column(J, k), *data->on, true);
      e[static_cast<std::size_t>(k)] = 0.0;
    }
    return 0;
  } catch (...) {
    data->error = std::current_exception();
    return -1;
  }
}

}  // namespace detail

/// Closed-form vehicle response of Yang, Lin & Yau (2004, JSV 272:471–493), docs/theory.md §3.3: a
/// light undamped sprung mass m_v [kg] on k_v [N/m] crossing the first mode of an undamped simply
/// supported beam excited by the moving gravity force m_v g only, from rest at x = 0, t = 0, for
/// 0 ≤ t ≤ L/v. UPWARD positive. Exact when the vehicle inertia force on the beam is negligible
/// (limit m_v → 0 at fixed ω_v; for the coupled solution the error is ~ max|y''|/g).
struct YangLinYauResponse {
  double contact_displacement = 0.0;  ///< u_c(t), first-mode beam deflection under the mass [m]
  double vehicle_displacement = 0.0;  ///< y(t) [m]
  double vehicle_acceleration = 0.0;  ///< y''(t) [m/s²]
};

/// The four spectral lines of the vehicle acceleration in the Yang–Lin–Yau closed form.
struct YangLinYauLines {
  double vehicle_frequency = 0.0;       ///< f_v = ω_v/2π [Hz]
  double driving_frequency = 0.0;       ///< v/L [Hz]
  double bridge_minus_frequency = 0.0;  ///< f_b − v/(2L) [Hz]
  double bridge_plus_frequency = 0.0;   ///< f_b + v/(2L) [Hz]
  double vehicle = 0.0;                 ///< acceleration amplitude of the f_v line [m/s²]
  double driving = 0.0;                 ///< … of the driving line [m/s²]
  double bridge_minus = 0.0;            ///< … of the f_b − v/(2L) line [m/s²]
  double bridge_plus = 0.0;             ///< … of the f_b + v/(2L) line [m/s²]
};

namespace detail {

/// Line frequencies W_k [rad/s], contact amplitudes A_k [m] and vehicle amplitudes H_k [m] of the
/// Yang–Lin–Yau closed form, and ω_v [rad/s]; see yang_lin_yau_closed_form.
struct YangLinYauTerms {
  double W[4];
  double A[4];
  double H[4];
  double omega_v;
};

inline YangLinYauTerms yang_lin_yau_terms(const SimplySupportedBeam& beam, double vehicle_mass,
                                          double vehicle_stiffness, double speed, double gravity) {
  const double L = beam.length;
  const double w = pi * speed / L;  // driving circular frequency
  const double wb = beam.circular_frequency(1);
  const double S = w / wb;
  YangLinYauTerms y{};
  y.omega_v = std::sqrt(vehicle_stiffness / vehicle_mass);
  const double D =
      -2.0 * vehicle_mass * gravity * L * L * L / (pi * pi * pi * pi * beam.flexural_rigidity);
  const double c = D / (2.0 * (1.0 - S * S));
  const double A[4] = {c, -c, -c * S, c * S};
  const double W[4] = {0.0, 2.0 * w, wb - w, wb + w};
  for (int k = 0; k < 4; ++k) {
    y.W[k] = W[k];
    y.A[k] = A[k];
    y.H[k] = A[k] / (1.0 - W[k] * W[k] / (y.omega_v * y.omega_v));
  }
  return y;
}

}  // namespace detail

/// u_c = Σ_k A_k cos W_k t,  y = Σ_k H_k (cos W_k t − cos ω_v t),  with W = {0, 2ω, ω_b − ω, ω_b +
/// ω}, A = D/(2(1 − S²))·{1, −1, −S, S}, H_k = A_k/(1 − W_k²/ω_v²), ω = πv/L, S = ω/ω_b, D = −2 m_v
/// g L³/(π⁴ EJ), ω_v = sqrt(k_v/m_v). t [s], speed v [m/s], gravity g [m/s²].
inline YangLinYauResponse yang_lin_yau_closed_form(const SimplySupportedBeam& beam,
                                                   double vehicle_mass, double vehicle_stiffness,
                                                   double speed, double t, double gravity = 9.81) {
  const detail::YangLinYauTerms y =
      detail::yang_lin_yau_terms(beam, vehicle_mass, vehicle_stiffness, speed, gravity);
  YangLinYauResponse r;
  const double cv = std::cos(y.omega_v * t);
  for (int k = 0; k < 4; ++k) {
    const double ck = std::cos(y.W[k] * t);
    r.contact_displacement += y.A[k] * ck;
    r.vehicle_displacement += y.H[k] * (ck - cv);
    r.vehicle_acceleration += y.H[k] * (-y.W[k] * y.W[k] * ck + y.omega_v * y.omega_v * cv);
  }
  return r;
}

/// Frequencies and acceleration amplitudes of the four lines of yang_lin_yau_closed_form:
/// vehicle |Σ H_k| ω_v², driving |H_1| (2ω)², bridge ∓ |H_{2,3}| (ω_b ∓ ω)².
inline YangLinYauLines yang_lin_yau_lines(const SimplySupportedBeam& beam, double vehicle_mass,
                                          double vehicle_stiffness, double speed,
                                          double gravity = 9.81) {
  const detail::YangLinYauTerms y =
      detail::yang_lin_yau_terms(beam, vehicle_mass, vehicle_stiffness, speed, gravity);
  YangLinYauLines l;
  l.vehicle_frequency = y.omega_v / (2.0 * pi);
  l.driving_frequency = y.W[1] / (2.0 * pi);
  l.bridge_minus_frequency = y.W[2] / (2.0 * pi);
  l.bridge_plus_frequency = y.W[3] / (2.0 * pi);
  l.vehicle = std::abs(y.H[0] + y.H[1] + y.H[2] + y.H[3]) * y.omega_v * y.omega_v;
  l.driving = std::abs(y.H[1]) * y.W[1] * y.W[1];
  l.bridge_minus = std::abs(y.H[2]) * y.W[2] * y.W[2];
  l.bridge_plus = std::abs(y.H[3]) * y.W[3] * y.W[3];
  return l;
}

/// Static axle loads W_i [N] of `vehicle` on a rigid flat road under gravity g [m/s²].
inline std::vector<double> static_axle_loads(const RigidBodyVehicle& vehicle,
                                             double gravity = 9.81) {
  ModalVbiProblem p;
  p.beam = {1.0, 1.0, 1.0};
  p.vehicle = vehicle;
  p.speed = 1.0;
  p.gravity = gravity;
  return detail::ModalVbiModel(p).static_axle_load();
}

/// Solves the coupled problem and samples it at `times` [s] (non-decreasing, ≥ 0). At an instant
/// where an axle enters or leaves the span, accelerations and contact forces are the left limits
/// (the piece that ends there), except at t = 0 (the piece that starts there).
/// Throws std::invalid_argument on bad input, std::runtime_error on a CVODE failure.
inline ModalVbiHistory solve_modal_vbi(const ModalVbiProblem& problem,
                                       const std::vector<double>& times,
                                       const ModalVbiOptions& options = {}) {
  if (times.empty()) throw std::invalid_argument("solve_modal_vbi: no output times");
  if (times.front() < 0.0 || !std::is_sorted(times.begin(), times.end()))
    throw std::invalid_argument("solve_modal_vbi: output times must be >= 0 and non-decreasing");
  const detail::ModalVbiModel model(problem);
  const int n = model.n_modes();
  const int nv = model.n_vehicle_dofs();
  const int ns = model.n_state();
  const std::size_t na = model.n_axles();
  const double L = problem.beam.length;

  ModalVbiHistory h;
  h.static_axle_load = model.static_axle_load();
  h.axle_displacement.assign(na, {});
  h.axle_acceleration.assign(na, {});
  h.contact_force.assign(na, {});
  h.contact_displacement.assign(na, {});

  std::vector<double> ydot(static_cast<std::size_t>(ns));
  detail::ModalVbiRates contact;
  const auto record = [&](double t, const double* y, const std::vector<char>& on) {
    model.rates(t, y, ydot.data(), on, false, &contact);
    double wm = 0.0, vm = 0.0, am = 0.0;
    for (int j = 1; j <= n; ++j) {
      const double phi = std::sin(j * pi / 2.0);  // φ_j(L/2)
      wm += y[j - 1] * phi;
      vm += y[n + j - 1] * phi;
      am += ydot[static_cast<std::size_t>(n + j - 1)] * phi;
    }
    h.time.push_back(t);
    h.midspan_displacement.push_back(wm);
    h.midspan_velocity.push_back(vm);
    h.midspan_acceleration.push_back(am);
    const double* z = y + 2 * n;
    const double* ddz = ydot.data() + 2 * n + nv;
    h.body_displacement.push_back(z[0]);
    h.body_acceleration.push_back(ddz[0]);
    const bool pitch = problem.vehicle.has_pitch;
    h.pitch.push_back(pitch ? z[1] : 0.0);
    h.pitch_acceleration.push_back(pitch ? ddz[1] : 0.0);
    for (std::size_t i = 0; i < na; ++i) {
      const int k = model.axle_dof(i);
      h.axle_displacement[i].push_back(k >= 0 ? z[k] : contact.contact_height[i]);
      h.axle_acceleration[i].push_back(k >= 0 ? ddz[k] : std::numeric_limits<double>::quiet_NaN());
      h.contact_force[i].push_back(contact.contact_force[i]);
      h.contact_displacement[i].push_back(contact.contact_displacement[i]);
    }
    h.modal_displacement.emplace_back(y, y + n);
  };

  // Tolerances scaled by the static midspan deflection under the whole vehicle weight.
  double weight = 0.0;
  for (double w : h.static_axle_load) weight += std::abs(w);
  double scale = weight * L * L * L / (48.0 * problem.beam.flexural_rigidity);
  if (!(scale > 0.0)) scale = 1e-3;
  const double rtol = options.relative_tolerance;
  const double atol_u = options.absolute_tolerance_displacement > 0.0
                            ? options.absolute_tolerance_displacement
                            : rtol * scale;
  const double atol_v = options.absolute_tolerance_velocity > 0.0
                            ? options.absolute_tolerance_velocity
                            : atol_u * model.circular_frequency(1);

  SUNContext raw_ctx = nullptr;
  if (SUNContext_Create(nullptr, &raw_ctx) != 0 || raw_ctx == nullptr)
    throw std::runtime_error("modal VBI reference: SUNContext_Create failed");
  const detail::ContextPtr ctx(raw_ctx);
  const detail::VectorPtr y(N_VNew_Serial(ns, ctx.get()));
  const detail::VectorPtr yout(N_VNew_Serial(ns, ctx.get()));
  const detail::VectorPtr atol(N_VNew_Serial(ns, ctx.get()));
  if (!y || !yout || !atol) throw std::runtime_error("modal VBI reference: N_VNew_Serial failed");
  double* yd = N_VGetArrayPointer(y.get());
  double* ad = N_VGetArrayPointer(atol.get());
  const std::vector<double> y0 = model.initial_state();
  std::copy(y0.begin(), y0.end(), yd);
  for (int k = 0; k < ns; ++k) {
    const bool velocity = (k >= n && k < 2 * n) || k >= 2 * n + nv;
    ad[k] = velocity ? atol_v : atol_u;
  }

  const detail::CvodeMemoryPtr mem(
      CVodeCreate(options.method == OdeMethod::bdf ? CV_BDF : CV_ADAMS, ctx.get()));
  if (!mem) throw std::runtime_error("modal VBI reference: CVodeCreate failed");
  detail::CvodeUserData data;
  data.model = &model;
  detail::check_cvode(CVodeInit(mem.get(), detail::modal_vbi_rhs, 0.0, y.get()), "CVodeInit");
  detail::check_cvode(CVodeSVtolerances(mem.get(), rtol, atol.get()), "CVodeSVtolerances");
  detail::check_cvode(CVodeSetUserData(mem.get(), &data), "CVodeSetUserData");
  detail::check_cvode(CVodeSetMaxNumSteps(mem.get(), options.max_steps), "CVodeSetMaxNumSteps");
  const detail::MatrixPtr J(SUNDenseMatrix(ns, ns, ctx.get()));
  if (!J) throw std::runtime_error("modal VBI reference: SUNDenseMatrix failed");
  const detail::LinearSolverPtr ls(SUNLinSol_Dense(y.get(), J.get(), ctx.get()));
  if (!ls) throw std::runtime_error("modal VBI reference: SUNLinSol_Dense failed");
  detail::check_cvode(CVodeSetLinearSolver(mem.get(), ls.get(), J.get()), "CVodeSetLinearSolver");
  detail::check_cvode(CVodeSetJacFn(mem.get(), detail::modal_vbi_jacobian), "CVodeSetJacFn");

  // Smooth pieces between axle entry/exit instants.
  const double t_end = times.back();
  std::vector<double> breaks{0.0};
  for (double e : model.events(0.0, t_end)) {
    if (e - breaks.back() > 1e-12 * (1.0 + t_end)) breaks.push_back(e);
  }
  if (t_end > breaks.back()) breaks.push_back(t_end);

  std::size_t next = 0;
  {
    const double t_mid = breaks.size() > 1 ? 0.5 * (breaks[0] + breaks[1]) : 0.0;
    const std::vector<char> on = model.on_span(t_mid);
    for (; next < times.size() && times[next] <= 0.0; ++next) record(0.0, yd, on);
  }
  for (std::size_t s = 0; s + 1 < breaks.size() && next < times.size(); ++s) {
    const double a = breaks[s];
    const double b = breaks[s + 1];
    const std::vector<char> on = model.on_span(0.5 * (a + b));
    data.on = &on;
    detail::check_cvode(CVodeReInit(mem.get(), a, y.get()), "CVodeReInit");
    detail::check_cvode(CVodeSetStopTime(mem.get(), b), "CVodeSetStopTime");
    double t_reached = a;
    while (next < times.size() && times[next] <= b) {
      const double t_out = times[next];
      if (t_out > t_reached) {
        const int flag = CVode(mem.get(), t_out, yout.get(), &t_reached, CV_NORMAL);
        if (data.error) std::rethrow_exception(data.error);
        detail::check_cvode(flag, "CVode");
        // Keep integrating from the internal state; yout only carries the interpolated output.
      }
      record(t_out, N_VGetArrayPointer(yout.get()), on);
      ++next;
    }
    if (s + 2 < breaks.size() && next < times.size()) {
      // Advance exactly to the break and take the state there for the restart.
      if (t_reached < b) {
        const int flag = CVode(mem.get(), b, yout.get(), &t_reached, CV_NORMAL);
        if (data.error) std::rethrow_exception(data.error);
        detail::check_cvode(flag, "CVode");
      }
      std::copy(N_VGetArrayPointer(yout.get()), N_VGetArrayPointer(yout.get()) + ns, yd);
    }
    long steps = 0;
    CVodeGetNumSteps(mem.get(), &steps);
    h.n_steps += steps;
  }
  return h;
}

}  // namespace vbi::reference
