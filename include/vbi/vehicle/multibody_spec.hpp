#pragma once
/// \file
/// A planar vehicle as data: rigid bodies (bounce, optionally pitch), axles (an unsprung mass on
/// a suspension below a body, with a tyre on the road), springs between two bodies and hinges
/// joining two bodies at a point (a tractor's fifth wheel, a bogie's pivot). Read from an INI file
/// (`vehicle.file`, io/vehicle_file.hpp) or a preset's data (data/vehicles/); assembled into the
/// matrices of the coupled solve by Vehicle (vehicle.hpp). docs/theory.md §1.3.
///
/// Positions x are along the vehicle, forward positive [m], from any origin the file chooses
/// (the presets put the front axle at 0). Every spring and hinge is vertical at its x.

#include <optional>
#include <string>
#include <vector>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

struct BodySpec {
  std::string name;
  double mass = 0.0;           ///< m [kg], > 0
  double pitch_inertia = 0.0;  ///< I about the centre of mass [kg m^2]; 0 = no pitch DOF
  double x = 0.0;              ///< centre of mass [m]
  double front = 0.0;          ///< the body's extent, front >= x >= rear [m]: where a hinge or
  double rear = 0.0;           ///< a spring may attach
  bool has_pitch() const { return pitch_inertia > 0.0; }
};

/// An unsprung mass below `body` on a suspension spring/dashpot at x, on a tyre to the road.
struct AxleSpec {
  std::string name;
  std::string body;                   ///< the body (or bogie) it hangs from
  double x = 0.0;                     ///< [m]
  double mass = 700.0;                ///< m_u [kg], > 0
  double suspension_stiffness = 4e5;  ///< k_s [N/m], > 0
  double suspension_damping = 1e4;    ///< c_s [N s/m], >= 0
  double tyre_stiffness = 1.75e6;     ///< k_t [N/m], > 0
  double tyre_damping = 0.0;          ///< c_t [N s/m], >= 0
};

/// A vertical spring/dashpot between body_a and body_b at x (e.g. a bogie on its frame).
struct SpringSpec {
  std::string name;
  std::string body_a, body_b;
  double x = 0.0;          ///< [m]
  double stiffness = 0.0;  ///< [N/m], > 0
  double damping = 0.0;    ///< [N s/m], >= 0
};

/// body_a and body_b share the point x (vertical displacement; free rotation).
struct HingeSpec {
  std::string name;
  std::string body_a, body_b;
  double x = 0.0;  ///< [m]
};

/// A tyre of a vehicle given as matrices: it acts on DOF `dof` of the matrices.
struct MatrixWheelSpec {
  std::string name;
  Index dof = 0;               ///< 0-based row of the matrices
  double x = 0.0;              ///< [m], distinct per wheel
  double tyre_stiffness = 0.0; ///< k_t [N/m], > 0
  double tyre_damping = 0.0;   ///< c_t [N s/m], >= 0
};

/// A vehicle as its matrices (from a multibody tool): M, C, K of the vehicle on its suspension,
/// without the tyres, over named DOFs; the tyres act on DOFs of it. A DOF whose name ends in
/// `_pitch` is a rotation [rad] about its body's centre of mass, any other a vertical
/// displacement [m]: gravity is then −g M r with r = 1 on the displacements, 0 on the rotations.
struct MatrixModelSpec {
  Matrix mass, damping, stiffness;     ///< n × n, symmetric; M positive definite
  std::vector<std::string> dof_names;  ///< n names, unique
  std::vector<MatrixWheelSpec> wheels;
};

struct MultibodySpec {
  std::string source;  ///< the file or preset it came from (for messages)
  /// When set, the vehicle is these matrices (and bodies, axles, springs, hinges are empty).
  std::optional<MatrixModelSpec> matrices;
  std::vector<BodySpec> bodies;
  std::vector<AxleSpec> axles;  ///< any order; the assembled vehicle numbers them front first
  std::vector<SpringSpec> springs;
  std::vector<HingeSpec> hinges;
  double gravity = 9.81;  ///< g [m/s^2]
};

/// The most axles (or wheels) of a vehicle: its matrices are dense and grow with their square.
constexpr std::size_t max_vehicle_axles = 1000;
/// The largest mass of a vehicle's body or axle [kg]: its weight and the static loads stay finite
/// (a 1e308 kg body made them NaN); a test's immovable body is 1e12 kg.
constexpr double max_vehicle_mass = 1e15;
/// The largest pitch inertia [kg m^2]: the largest mass at 100 m.
constexpr double max_vehicle_inertia = 1e19;

/// Checks what the fields cannot say alone: names unique and resolvable, a hinge or spring
/// within the extent of both its bodies, an axle on a known body, positive masses and
/// stiffnesses, at least one axle, no two axles at the same x. Throws
/// SpecError(vehicle_file) whose value names the section (`hinge.fifth_wheel x = 3`).
void validate(const MultibodySpec& spec);

}  // namespace vbi
