#include "vbi/vehicle/multibody_spec.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Cholesky>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

/// A fault of one section of the vehicle's data: "<source>: [kind.name] what".
SpecError fault(const MultibodySpec& spec, const std::string& section, const std::string& what,
                const std::string& allowed) {
  return SpecError("vehicle.file",
                   spec.source + ": [" + section + "]" + (what.empty() ? "" : " " + what), allowed);
}

const BodySpec* find_body(const MultibodySpec& spec, const std::string& name) {
  for (const BodySpec& b : spec.bodies)
    if (b.name == name) return &b;
  return nullptr;
}

std::string extent_text(const BodySpec& b) {
  return b.name + " extends over " + format_number(b.rear) + " .. " + format_number(b.front) +
         " m";
}

/// `x` must lie on body `name` (within its extent; 1 µm of slack for round-off).
void check_on_body(const MultibodySpec& spec, const std::string& section, const std::string& name,
                   double x, const std::string& key) {
  const BodySpec* b = find_body(spec, name);
  if (b == nullptr) {
    std::string names;
    for (const BodySpec& body : spec.bodies) names += (names.empty() ? "" : ", ") + body.name;
    throw fault(spec, section, key + " = " + name,
                "is not a body of this vehicle (bodies: " + names + ")");
  }
  if (!(x >= b->rear - 1e-6 && x <= b->front + 1e-6))
    throw fault(spec, section, "x = " + format_number(x),
                "must lie on " + name + " (" + extent_text(*b) + ")");
}

/// A spring or hinge (`what`) joins two different bodies at a point x on both.
void check_joint(const MultibodySpec& spec, const std::string& section, const std::string& what,
                 const std::string& body_a, const std::string& body_b, double x) {
  if (body_a == body_b)
    throw fault(spec, section, "bodies = " + body_a + ", " + body_b,
                what + " joins two different bodies");
  check_on_body(spec, section, body_a, x, "bodies");
  check_on_body(spec, section, body_b, x, "bodies");
}

void check_positive(const MultibodySpec& spec, const std::string& section, const char* key,
                    double value, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw fault(spec, section, std::string(key) + " = " + format_number(value),
                std::string("must be > 0 [") + unit + "]");
}

/// A mass [kg] or inertia [kg m^2] within its bound (`largest`, multibody_spec.hpp).
void check_mass(const MultibodySpec& spec, const std::string& section, const char* key,
                double value, double largest, const char* unit) {
  if (!(value <= largest))
    throw fault(spec, section, std::string(key) + " = " + format_number(value),
                std::string("must be <= ") + format_number(largest) + " [" + unit + "]");
}

void check_non_negative(const MultibodySpec& spec, const std::string& section, const char* key,
                        double value, const char* unit) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw fault(spec, section, std::string(key) + " = " + format_number(value),
                std::string("must be >= 0 [") + unit + "]");
}

/// A vehicle given as matrices: sizes, symmetry, M positive definite, its wheels.
void validate_matrices(const MultibodySpec& spec, const MatrixModelSpec& m) {
  if (!spec.bodies.empty() || !spec.axles.empty() || !spec.springs.empty() ||
      !spec.hinges.empty())
    throw fault(spec, "matrices", "",
                "a vehicle given as matrices has no [body.*], [axle.*], [spring.*] or [hinge.*] "
                "sections (its tyres are [wheel.NAME] sections)");
  const Index n = static_cast<Index>(m.dof_names.size());
  if (n == 0) throw fault(spec, "matrices", "dofs", "must name the DOFs, one per row");
  const auto check = [&](const Matrix& a, const char* key) {
    if (a.rows() != n || a.cols() != n)
      throw fault(spec, "matrices", std::string(key) + " (" + std::to_string(a.rows()) + " x " +
                                        std::to_string(a.cols()) + ")",
                  "must be " + std::to_string(n) + " x " + std::to_string(n) +
                      ", one row and column per DOF of `dofs`");
    if (!a.allFinite())
      throw fault(spec, "matrices", key, "must hold finite numbers");
    const double scale = std::max(a.cwiseAbs().maxCoeff(), 1e-300);
    if ((a - a.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
      throw fault(spec, "matrices", key, "must be symmetric (to 1e-12 of its largest entry)");
  };
  check(m.mass, "mass");
  check(m.damping, "damping");
  check(m.stiffness, "stiffness");
  if (Eigen::LLT<Matrix>(m.mass).info() != Eigen::Success)
    throw fault(spec, "matrices", "mass", "must be positive definite (every DOF with inertia)");
  std::set<std::string> names(m.dof_names.begin(), m.dof_names.end());
  if (names.size() != m.dof_names.size())
    throw fault(spec, "matrices", "dofs", "the DOF names must be unique");
  if (m.wheels.empty())
    throw fault(spec, "wheel.*", "", "the vehicle needs at least one [wheel.NAME] section");
  for (const MatrixWheelSpec& w : m.wheels) {
    const std::string section = "wheel." + w.name;
    check_positive(spec, section, "tyre_stiffness", w.tyre_stiffness, "N/m");
    check_non_negative(spec, section, "tyre_damping", w.tyre_damping, "N s/m");
    for (const MatrixWheelSpec& other : m.wheels)
      if (&other != &w && (other.x == w.x || other.dof == w.dof))
        throw fault(spec, section, "",
                    "two wheels at the same position or on the same DOF (" + other.name +
                        "): each wheel has its own DOF and x");
  }
}

}  // namespace

void validate(const MultibodySpec& spec) {
  if (spec.matrices) {
    validate_matrices(spec, *spec.matrices);
    if (!(spec.gravity > 0.0))
      throw fault(spec, "gravity", format_number(spec.gravity), "must be > 0 [m/s^2]");
    return;
  }
  if (spec.bodies.empty())
    throw fault(spec, "body.*", "", "the vehicle needs at least one [body.NAME] section");
  if (spec.axles.empty())
    throw fault(spec, "axle.*", "", "the vehicle needs at least one [axle.NAME] section");
  if (spec.axles.size() > max_vehicle_axles)
    throw fault(spec, "axle.*", std::to_string(spec.axles.size()) + " axles",
                "at most " + std::to_string(max_vehicle_axles) + " axles");
  std::set<std::string> names;
  for (const BodySpec& b : spec.bodies) {
    const std::string section = "body." + b.name;
    if (!names.insert(b.name).second)
      throw fault(spec, section, "", "a second body of that name: names must be unique");
    check_positive(spec, section, "mass", b.mass, "kg");
    check_mass(spec, section, "mass", b.mass, max_vehicle_mass, "kg");
    check_non_negative(spec, section, "pitch_inertia", b.pitch_inertia, "kg m^2");
    check_mass(spec, section, "pitch_inertia", b.pitch_inertia, max_vehicle_inertia,
               "kg m^2");
    if (!(b.rear <= b.x && b.x <= b.front))
      throw fault(spec, section, "x = " + format_number(b.x),
                  "the centre of mass must lie within the body: rear <= x <= front (" +
                      extent_text(b) + ")");
  }
  for (const AxleSpec& a : spec.axles) {
    const std::string section = "axle." + a.name;
    check_on_body(spec, section, a.body, a.x, "body");
    check_positive(spec, section, "mass", a.mass, "kg");
    check_mass(spec, section, "mass", a.mass, max_vehicle_mass, "kg");
    check_positive(spec, section, "suspension_stiffness", a.suspension_stiffness, "N/m");
    check_non_negative(spec, section, "suspension_damping", a.suspension_damping, "N s/m");
    check_positive(spec, section, "tyre_stiffness", a.tyre_stiffness, "N/m");
    check_non_negative(spec, section, "tyre_damping", a.tyre_damping, "N s/m");
    for (const AxleSpec& other : spec.axles)
      if (&other != &a && other.x == a.x)
        throw fault(spec, section, "x = " + format_number(a.x),
                    "two axles at the same position (" + other.name +
                        "): axles need distinct x along the vehicle");
  }
  for (const SpringSpec& s : spec.springs) {
    const std::string section = "spring." + s.name;
    check_joint(spec, section, "a spring", s.body_a, s.body_b, s.x);
    check_positive(spec, section, "stiffness", s.stiffness, "N/m");
    check_non_negative(spec, section, "damping", s.damping, "N s/m");
  }
  for (const HingeSpec& h : spec.hinges)
    check_joint(spec, "hinge." + h.name, "a hinge", h.body_a, h.body_b, h.x);
  if (!(spec.gravity > 0.0))
    throw fault(spec, "gravity", format_number(spec.gravity), "must be > 0 [m/s^2]");
}

}  // namespace vbi
