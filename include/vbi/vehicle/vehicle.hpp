#pragma once
/// \file
/// A planar vehicle assembled into the matrices of the coupled solve. Two ways to give it:
///  * VehicleSpec: one rigid body (bounce, optionally pitch) on N axles — the quarter car (one
///    axle, no pitch), the half car and any rigid N-axle vehicle (the seed study's presets);
///  * a MultibodySpec (multibody_spec.hpp): several bodies, bogies, hinges and springs, from a
///    file or a preset's data (a tractor–semitrailer, a truck with a tandem bogie).
/// Both are assembled by the same code: a VehicleSpec is the multibody vehicle of one body.
/// docs/theory.md §1.1 and §1.3.
///
/// Coordinates, upward positive and measured from static equilibrium on a rigid flat road: for
/// each body in order its bounce y [m] and, if it pitches, its pitch θ (nose up +) [rad]; then
/// each axle's y_u [m], front first. A hinge is a constraint between coordinates: it is removed
/// by expressing one coordinate of the hinged bodies by the others (q = T p), so the vehicle's
/// DOFs p are the coordinates that remain, and the axles always remain (each tyre acts on one
/// DOF, as the coupled solve needs). Without hinges p = q.

#include <memory>
#include <string>
#include <vector>

#include "vbi/linalg/sparse.hpp"
#include "vbi/vehicle/multibody_spec.hpp"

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
  /// When set, the vehicle is this multibody model and the fields above are not used (its
  /// gravity is `multibody->gravity`). Shared by the copies of a scenario.
  std::shared_ptr<const MultibodySpec> multibody;
};

/// The largest ratio of an axle's tyre and suspension stiffnesses (either way round).
constexpr double max_stiffness_ratio = 1e9;

/// The invariants between the fields (axle count and pitch, offsets decreasing, centre of mass
/// between the axles): SpecError(vehicle_axle_offsets); masses within max_vehicle_mass and
/// max_vehicle_inertia (vehicle.body_mass, vehicle.body_pitch_inertia, vehicle.axle_mass); an
/// axle's tyre and
/// suspension within max_stiffness_ratio of each other (vehicle.tyre_stiffness or
/// vehicle.suspension_stiffness); a multibody vehicle: validate() of multibody_spec.hpp. Single
/// values are checked by io/.
void validate(const VehicleSpec& spec);

/// The rigid body on N axles as multibody data: body "body" with its centre of mass at x = 0,
/// axle i at x = offset_i.
MultibodySpec to_multibody(const VehicleSpec& spec);

/// Distance from the front axle back to each axle [m], front first ({0} for one axle).
std::vector<double> axle_distances_behind_front(const VehicleSpec& spec);

/// One tyre of the assembled vehicle.
struct Wheel {
  Index dof = 0;                      ///< the vehicle DOF the tyre acts on (its axle's y_u)
  double distance_behind_front = 0.0; ///< from the front axle back [m]
  double unsprung_mass = 0.0;         ///< the axle's mass [kg]
  double suspension_stiffness = 0.0;  ///< the axle's suspension [N/m]
  double tyre_stiffness = 0.0;        ///< k_t [N/m]
  double tyre_damping = 0.0;          ///< c_t [N s/m]
};

/// A physical coordinate of the vehicle (a body's bounce or pitch, an axle's displacement) as a
/// combination of its DOFs: value = row · p (a unit row unless a hinge eliminated it).
struct VehicleCoordinate {
  std::string name;       ///< "body" / "body_pitch" (one body), "body2" / "body2_pitch", "axle3"
  bool rotation = false;  ///< a pitch [rad], else a displacement [m]
  int axle = -1;          ///< 0-based axle index for an axle's coordinate, else -1
  Index dof = -1;         ///< the DOF it is, or -1 when it is a combination of DOFs
  Vector row;             ///< over the DOFs
};

class Vehicle {
 public:
  explicit Vehicle(const VehicleSpec& spec);
  explicit Vehicle(const MultibodySpec& spec);

  Index n_dofs() const { return mass_.rows(); }
  int n_axles() const { return static_cast<int>(wheels_.size()); }
  const Wheel& axle(int i) const { return wheels_[i]; }
  Index axle_dof(int i) const { return wheels_[i].dof; }
  int n_bodies() const { return n_bodies_; }

  const Matrix& mass() const { return mass_; }  ///< M_v
  /// C_v, suspension and tyre dashpots (tyres on a rigid road) [N s/m].
  const Matrix& damping() const { return damping_; }
  /// K_v, suspension and tyre springs (tyres on a rigid road) [N/m].
  const Matrix& stiffness() const { return stiffness_; }
  /// The same without the tyre terms: the forces the bodies and axles exert on each other.
  const Matrix& suspension_damping() const { return suspension_damping_; }
  const Matrix& suspension_stiffness() const { return suspension_stiffness_; }

  /// Static tyre loads W_i [N] (compression positive) from equilibrium on a rigid flat road.
  const std::vector<double>& static_axle_loads() const { return static_loads_; }
  /// Distance from the front axle back to axle i [m] (0 for the front axle).
  double distance_behind_front(int i) const { return wheels_[i].distance_behind_front; }
  /// Front-to-rear axle distance [m].
  double length() const { return wheels_.back().distance_behind_front; }
  /// Natural frequencies on rigid ground [Hz], ascending.
  std::vector<double> rigid_ground_frequencies_hz() const;

  /// The physical coordinates, bodies first (bounce, pitch), then the axles front first.
  const std::vector<VehicleCoordinate>& coordinates() const { return coordinates_; }
  /// Whether DOF j is a pitch [rad] (else a displacement [m]).
  bool is_rotation(Index j) const { return dof_rotation_[j]; }
  /// "the bounce of body2", "the pitch of body", "axle 3": for messages.
  const std::string& describe_dof(Index j) const { return dof_descriptions_[j]; }
  /// q = T p: the coordinates from the DOFs (identity without hinges).
  const Matrix& coordinate_map() const { return coordinate_map_; }

 private:
  void assemble(const MultibodySpec& spec);
  void assemble_matrices(const MultibodySpec& spec);
  /// What every vehicle shares once K_v and its wheels are known: the mechanism test and the
  /// static tyre loads under `weight` (axle_names[i] names wheel i in messages).
  void check_stiffness(const std::string& source) const;
  void set_static_loads(const Vector& weight, const std::vector<std::string>& axle_names,
                        const std::string& source);

  int n_bodies_ = 0;
  Matrix mass_, damping_, stiffness_, suspension_damping_, suspension_stiffness_;
  Matrix coordinate_map_;
  std::vector<Wheel> wheels_;
  std::vector<double> static_loads_;
  std::vector<VehicleCoordinate> coordinates_;
  std::vector<bool> dof_rotation_;
  std::vector<std::string> dof_descriptions_;
};

}  // namespace vbi
