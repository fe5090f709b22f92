#pragma once
/// \file
/// A vehicle as data: a rigid body (bounce, optionally pitch) on N axles, each an unsprung mass on
/// a suspension spring/dashpot below the body and a tyre spring/dashpot on the road. Quarter-car
/// (one axle, no pitch), half-car (two axles and pitch) and any N-axle rigid vehicle are the same
/// code with different data. docs/theory.md §1.1.
///
/// DOFs, upward positive and measured from static equilibrium on a rigid flat road:
///   [y_s (body bounce) [m], θ (pitch, nose up +) [rad] if pitch, y_u1 .. y_uN (axles) [m]].

#include <string>
#include <vector>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

struct Axle {
  double offset = 0.0;                ///< d: signed distance ahead of the body's centre of mass [m]
  double unsprung_mass = 700.0;       ///< m_u [kg]
  double suspension_stiffness = 4e5;  ///< k_s [N/m]
  double suspension_damping = 1e4;    ///< c_s [N s/m]
  double tyre_stiffness = 1.75e6;     ///< k_t [N/m]
  double tyre_damping = 0.0;          ///< c_t [N s/m]
};

struct VehicleSpec {
  double body_mass = 16200.0;           ///< m_s [kg]
  double body_pitch_inertia = 93000.0;  ///< I_s [kg m^2] (ignored without pitch)
  bool pitch = true;                    ///< false: quarter-car (one axle)
  std::vector<Axle> axles;              ///< front first (offsets strictly decreasing)
  double gravity = 9.81;                ///< g [m/s^2]
};

/// The invariants between the fields (axle count and pitch, offsets decreasing, centre of mass
/// between the axles): SpecError(vehicle_axle_offsets). Single values are checked by io/.
void validate(const VehicleSpec& spec);

class Vehicle {
 public:
  explicit Vehicle(const VehicleSpec& spec);

  Index n_dofs() const { return n_dofs_; }
  int n_axles() const { return static_cast<int>(spec_.axles.size()); }
  bool has_pitch() const { return spec_.pitch; }
  const VehicleSpec& spec() const { return spec_; }
  const Axle& axle(int i) const { return spec_.axles[i]; }
  Index axle_dof(int i) const { return (spec_.pitch ? 2 : 1) + i; }

  const Matrix& mass() const { return mass_; }  ///< M_v
  /// C_v, suspension and tyre dashpots (tyres on a rigid road) [N s/m].
  const Matrix& damping() const { return damping_; }
  /// K_v, suspension and tyre springs (tyres on a rigid road) [N/m].
  const Matrix& stiffness() const { return stiffness_; }
  /// The same without the tyre terms: the forces the body and axles exert on each other.
  const Matrix& suspension_damping() const { return suspension_damping_; }
  const Matrix& suspension_stiffness() const { return suspension_stiffness_; }

  /// Static tyre loads W_i [N] (compression positive) from equilibrium on a rigid flat road.
  const std::vector<double>& static_axle_loads() const { return static_loads_; }
  /// Distance from the front axle back to axle i [m] (0 for the front axle).
  double distance_behind_front(int i) const {
    return spec_.axles.front().offset - spec_.axles[i].offset;
  }
  /// Front-to-rear axle distance [m].
  double length() const { return distance_behind_front(n_axles() - 1); }
  /// Natural frequencies on rigid ground [Hz], ascending.
  std::vector<double> rigid_ground_frequencies_hz() const;

 private:
  VehicleSpec spec_;
  Index n_dofs_;
  Matrix mass_, damping_, stiffness_, suspension_damping_, suspension_stiffness_;
  std::vector<double> static_loads_;
};

}  // namespace vbi
