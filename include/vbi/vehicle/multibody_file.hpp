#pragma once
/// \file
/// A multibody vehicle written as INI sections, the format of `vehicle.file` and of the presets
/// in data/vehicles/ (compiled in). docs/interface.md "Vehicle files":
///
///   description = one line for --help            (optional)
///   [body.tractor]   mass, pitch_inertia (0 or absent: no pitch), x, front, rear
///   [axle.steer]     body, x, mass, suspension_stiffness, suspension_damping (default 0),
///                    tyre_stiffness, tyre_damping (default 0)
///   [spring.pivot]   bodies = a, b   x, stiffness, damping (default 0)
///   [hinge.fifth]    bodies = a, b   x
///
/// or a vehicle as matrices (from a multibody tool), M, C, K without the tyres:
///   [matrices]       mass, damping, stiffness (CSV files of n rows of n numbers, paths relative
///                    to the vehicle file's folder), dofs = n names (`*_pitch`: a rotation)
///   [wheel.front]    dof (one of dofs), x, tyre_stiffness, tyre_damping (default 0)
///
/// x [m] along the vehicle, forward positive, any origin; SI units throughout. Bodies are
/// numbered in the order of their first line (body1, body2, ... in the history columns).

#include <string>

#include "vbi/vehicle/multibody_spec.hpp"

namespace vbi {

/// Parses the text; `source` names it in messages, `folder` is where relative matrix files are
/// found. Throws SpecError(vehicle_file) naming the section and key for an unknown section or
/// key, a missing or malformed value; the result is validated (multibody_spec.hpp).
MultibodySpec parse_multibody(const std::string& text, const std::string& source,
                              const std::string& folder = ".");

/// The same from a file (SpecError(vehicle_file) if it cannot be read).
MultibodySpec read_multibody_file(const std::string& path);

}  // namespace vbi
