#include "vbi/vehicle/vehicle.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

void validate(const VehicleSpec& spec) {
  if (spec.multibody) {
    validate(*spec.multibody);
    return;
  }
  // Single values (masses, stiffnesses > 0, dampings >= 0) are checked where the keys are read;
  // these are the invariants between them.
  const auto offsets_error = [](const std::string& value, const std::string& allowed) {
    return SpecError("vehicle.axle_offsets", value, allowed);
  };
  if (spec.axles.empty()) throw offsets_error("", "the vehicle needs at least one axle");
  // The vehicle's matrices are dense: 10^5 axles would take 80 GB each (bad_alloc).
  if (spec.axles.size() > max_vehicle_axles)
    throw offsets_error(std::to_string(spec.axles.size()) + " axles",
                        "at most " + std::to_string(max_vehicle_axles) + " axles");
  // Masses whose weight is a finite number, so that the static loads are too (a 1e308 kg body
  // made them NaN).
  const auto check_mass = [](const char* key, double m, double largest, const char* unit) {
    if (!(m <= largest))
      throw SpecError(key, format_number(m),
                      std::string("must be > 0 and <= ") + format_number(largest) + " [" + unit +
                          "]");
  };
  check_mass("vehicle.body_mass", spec.body_mass, max_vehicle_mass, "kg");
  if (spec.pitch)
    check_mass("vehicle.body_pitch_inertia", spec.body_pitch_inertia, max_vehicle_inertia,
               "kg m^2");
  for (const Axle& a : spec.axles) {
    check_mass("vehicle.axle_mass", a.unsprung_mass, max_vehicle_mass, "kg");
    // A tyre and its suspension in series: K_v's eigenvalues are then about k_t and k_s, and the
    // mechanism test (the smallest above 1e-10 of the largest) would take a ratio past 1e10 for a
    // body free to move. Within 1e9 that test keeps a decade of margin.
    const double ratio = a.tyre_stiffness / a.suspension_stiffness;
    if (!(ratio <= max_stiffness_ratio && ratio >= 1.0 / max_stiffness_ratio)) {
      const bool tyre = ratio > 1.0;
      throw SpecError(tyre ? "vehicle.tyre_stiffness" : "vehicle.suspension_stiffness",
                      format_number(tyre ? a.tyre_stiffness : a.suspension_stiffness),
                      std::string("is ") + format_number(tyre ? ratio : 1.0 / ratio) +
                          " times the " + (tyre ? "suspension" : "tyre") + " stiffness (" +
                          format_number(tyre ? a.suspension_stiffness : a.tyre_stiffness) +
                          " N/m); the two must lie within a factor 1e9 of each other, past which "
                          "the vehicle's stiffness matrix is singular to double precision [N/m]");
    }
  }
  if (!spec.pitch && spec.axles.size() != 1)
    throw offsets_error(std::to_string(spec.axles.size()) + " axles",
                        "a vehicle without pitch has exactly one axle");
  if (spec.pitch && spec.axles.size() < 2)
    throw offsets_error(std::to_string(spec.axles.size()) + " axle(s)",
                        "a vehicle with pitch needs at least two axles");
  for (std::size_t i = 1; i < spec.axles.size(); ++i)
    if (!(spec.axles[i].offset < spec.axles[i - 1].offset))
      throw offsets_error(
          format_number(spec.axles[i].offset),
          "axle offsets must decrease strictly from front to rear (axle spacing > 0)");
  if (spec.pitch && !(spec.axles.front().offset > 0.0 && spec.axles.back().offset < 0.0))
    throw offsets_error(format_number(spec.axles.front().offset),
                        "the body's centre of mass must lie between the front and the rear axle");
}

MultibodySpec to_multibody(const VehicleSpec& spec) {
  if (spec.multibody) return *spec.multibody;
  MultibodySpec m;
  m.source = "the rigid vehicle";
  BodySpec body;
  body.name = "body";
  body.mass = spec.body_mass;
  body.pitch_inertia = spec.pitch ? spec.body_pitch_inertia : 0.0;
  body.x = 0.0;
  for (const Axle& a : spec.axles) {
    body.front = std::max(body.front, a.offset);
    body.rear = std::min(body.rear, a.offset);
  }
  m.bodies.push_back(body);
  for (std::size_t i = 0; i < spec.axles.size(); ++i) {
    const Axle& a = spec.axles[i];
    m.axles.push_back(AxleSpec{"axle" + std::to_string(i + 1), "body", a.offset, a.unsprung_mass,
                               a.suspension_stiffness, a.suspension_damping, a.tyre_stiffness,
                               a.tyre_damping});
  }
  m.gravity = spec.gravity;
  return m;
}

std::vector<double> axle_distances_behind_front(const VehicleSpec& spec) {
  std::vector<double> x;
  if (spec.multibody && spec.multibody->matrices)
    for (const MatrixWheelSpec& w : spec.multibody->matrices->wheels) x.push_back(w.x);
  else if (spec.multibody)
    for (const AxleSpec& a : spec.multibody->axles) x.push_back(a.x);
  else
    for (const Axle& a : spec.axles) x.push_back(a.offset);
  std::sort(x.begin(), x.end(), std::greater<>());
  const double front = x.empty() ? 0.0 : x.front();
  for (double& d : x) d = front - d;
  return x;
}

Vehicle::Vehicle(const VehicleSpec& spec) {
  validate(spec);  // the rigid vehicle's own messages first (vehicle.axle_offsets)
  *this = Vehicle(to_multibody(spec));
}

Vehicle::Vehicle(const MultibodySpec& spec) {
  validate(spec);
  if (spec.matrices)
    assemble_matrices(spec);
  else
    assemble(spec);
}

namespace {

/// The vehicle's coordinates before the hinges: each body's bounce and pitch, then each axle.
struct CoordinateLayout {
  std::vector<Index> bounce, pitch;  ///< per body; pitch -1 without
  std::vector<Index> axle;           ///< per axle, in the sorted (front-first) order
  std::vector<int> axle_order;       ///< sorted position -> index in spec.axles
  Index n = 0;
};

CoordinateLayout layout_of(const MultibodySpec& spec) {
  CoordinateLayout c;
  for (const BodySpec& b : spec.bodies) {
    c.bounce.push_back(c.n++);
    c.pitch.push_back(b.has_pitch() ? c.n++ : -1);
  }
  c.axle_order.resize(spec.axles.size());
  std::iota(c.axle_order.begin(), c.axle_order.end(), 0);
  std::stable_sort(c.axle_order.begin(), c.axle_order.end(),
                   [&](int a, int b) { return spec.axles[a].x > spec.axles[b].x; });
  for (std::size_t i = 0; i < spec.axles.size(); ++i) c.axle.push_back(c.n++);
  return c;
}

int body_index(const MultibodySpec& spec, const std::string& name) {
  for (std::size_t i = 0; i < spec.bodies.size(); ++i)
    if (spec.bodies[i].name == name) return static_cast<int>(i);
  return -1;  // validate() has refused unknown names
}

/// The gradient over the coordinates of the vertical displacement of body k's point x,
/// y_k + (x − x_k) θ_k, added with `sign` into b.
void add_point(const MultibodySpec& spec, const CoordinateLayout& c, int k, double x, double sign,
               Vector& b) {
  b[c.bounce[k]] += sign;
  if (c.pitch[k] >= 0) b[c.pitch[k]] += sign * (x - spec.bodies[k].x);
}

}  // namespace

void Vehicle::assemble(const MultibodySpec& spec) {
  const CoordinateLayout c = layout_of(spec);
  n_bodies_ = static_cast<int>(spec.bodies.size());
  const Index n = c.n;
  Matrix mass = Matrix::Zero(n, n), ks = Matrix::Zero(n, n), cs = Matrix::Zero(n, n);
  for (int k = 0; k < n_bodies_; ++k) {
    mass(c.bounce[k], c.bounce[k]) = spec.bodies[k].mass;
    if (c.pitch[k] >= 0) mass(c.pitch[k], c.pitch[k]) = spec.bodies[k].pitch_inertia;
  }
  // Each spring contributes k b bᵀ, b the gradient of its elongation over the coordinates.
  for (std::size_t i = 0; i < c.axle.size(); ++i) {
    const AxleSpec& a = spec.axles[c.axle_order[i]];
    const Index u = c.axle[i];
    mass(u, u) = a.mass;
    Vector b = Vector::Zero(n);
    add_point(spec, c, body_index(spec, a.body), a.x, 1.0, b);
    b[u] = -1.0;
    ks += a.suspension_stiffness * b * b.transpose();
    cs += a.suspension_damping * b * b.transpose();
  }
  for (const SpringSpec& s : spec.springs) {
    Vector b = Vector::Zero(n);
    add_point(spec, c, body_index(spec, s.body_a), s.x, 1.0, b);
    add_point(spec, c, body_index(spec, s.body_b), s.x, -1.0, b);
    ks += s.stiffness * b * b.transpose();
    cs += s.damping * b * b.transpose();
  }
  Matrix k_full = ks, c_full = cs;
  for (std::size_t i = 0; i < c.axle.size(); ++i) {
    const AxleSpec& a = spec.axles[c.axle_order[i]];
    k_full(c.axle[i], c.axle[i]) += a.tyre_stiffness;
    c_full(c.axle[i], c.axle[i]) += a.tyre_damping;
  }
  // Gravity at the centres of mass (no moment about them).
  Vector weight = Vector::Zero(n);
  for (int k = 0; k < n_bodies_; ++k) weight[c.bounce[k]] = -spec.bodies[k].mass * spec.gravity;
  for (std::size_t i = 0; i < c.axle.size(); ++i)
    weight[c.axle[i]] = -spec.axles[c.axle_order[i]].mass * spec.gravity;

  // The hinges: each is one linear constraint B q = 0 on the coordinates. Eliminate one DOF per
  // hinge (never an axle's: every tyre keeps its own DOF), preferring the second body's bounce;
  // q = T p with T's rows of the remaining DOFs unit rows.
  std::vector<Index> kept(static_cast<std::size_t>(n));  // coordinate of each current DOF
  std::iota(kept.begin(), kept.end(), Index{0});
  Matrix t = Matrix::Identity(n, n);
  for (const HingeSpec& h : spec.hinges) {
    Vector b = Vector::Zero(n);
    const int ka = body_index(spec, h.body_a), kb = body_index(spec, h.body_b);
    add_point(spec, c, ka, h.x, 1.0, b);
    add_point(spec, c, kb, h.x, -1.0, b);
    const Vector row = t.transpose() * b;  // the constraint over the current DOFs
    Index pivot = -1;
    double largest = 0.0;
    for (Index j = 0; j < row.size(); ++j) {
      const bool is_axle = std::find(c.axle.begin(), c.axle.end(), kept[j]) != c.axle.end();
      if (is_axle) continue;
      if (std::abs(row[j]) > largest) largest = std::abs(row[j]), pivot = j;
    }
    const double tiny = 1e-9 * std::max(1.0, row.cwiseAbs().maxCoeff());
    for (Index j = 0; j < row.size(); ++j)  // the second body's bounce, while it is a DOF
      if (kept[j] == c.bounce[kb] && std::abs(row[j]) > tiny) pivot = j;
    if (pivot < 0 || largest <= tiny)
      throw SpecError("vehicle.file", spec.source + ": [hinge." + h.name + "]",
                      "this hinge repeats what the other hinges already impose (a redundant "
                      "constraint): remove it");
    // p_pivot = −Σ_{j≠pivot} row_j / row_pivot p_j.
    Matrix reduce = Matrix::Zero(row.size(), row.size() - 1);
    for (Index j = 0, col = 0; j < row.size(); ++j) {
      if (j == pivot) continue;
      reduce(j, col) = 1.0;
      reduce(pivot, col) = -row[j] / row[pivot];
      ++col;
    }
    t = (t * reduce).eval();
    kept.erase(kept.begin() + pivot);
  }
  if (spec.hinges.empty()) {
    mass_ = mass;
    suspension_stiffness_ = ks;
    suspension_damping_ = cs;
    stiffness_ = k_full;
    damping_ = c_full;
  } else {
    mass_ = t.transpose() * mass * t;
    suspension_stiffness_ = t.transpose() * ks * t;
    suspension_damping_ = t.transpose() * cs * t;
    stiffness_ = t.transpose() * k_full * t;
    damping_ = t.transpose() * c_full * t;
    weight = (t.transpose() * weight).eval();
  }
  coordinate_map_ = t;
  const Index n_dofs = t.cols();
  const auto dof_of = [&](Index coordinate) {
    const auto it = std::find(kept.begin(), kept.end(), coordinate);
    return it == kept.end() ? Index{-1} : static_cast<Index>(it - kept.begin());
  };

  const double x_front = spec.axles[c.axle_order.front()].x;
  wheels_.clear();
  std::vector<std::string> axle_names;
  for (std::size_t i = 0; i < c.axle.size(); ++i) {
    const AxleSpec& a = spec.axles[c.axle_order[i]];
    wheels_.push_back(Wheel{dof_of(c.axle[i]), x_front - a.x, a.mass, a.suspension_stiffness,
                            a.tyre_stiffness, a.tyre_damping});
    axle_names.push_back("axle." + a.name);
  }
  check_stiffness(spec.source);
  set_static_loads(weight, axle_names, spec.source);

  // The physical coordinates, named for the history columns.
  coordinates_.clear();
  const auto body_name = [&](int k) {
    return n_bodies_ == 1 ? std::string("body") : "body" + std::to_string(k + 1);
  };
  const auto add_coordinate = [&](Index q, std::string name, bool rotation, int axle) {
    VehicleCoordinate vc;
    vc.name = std::move(name);
    vc.rotation = rotation;
    vc.axle = axle;
    vc.dof = dof_of(q);
    vc.row = t.row(q).transpose();
    coordinates_.push_back(std::move(vc));
  };
  for (int k = 0; k < n_bodies_; ++k) {
    add_coordinate(c.bounce[k], body_name(k), false, -1);
    if (c.pitch[k] >= 0) add_coordinate(c.pitch[k], body_name(k) + "_pitch", true, -1);
  }
  for (std::size_t i = 0; i < c.axle.size(); ++i)
    add_coordinate(c.axle[i], "axle" + std::to_string(i + 1), false, static_cast<int>(i));

  dof_rotation_.assign(static_cast<std::size_t>(n_dofs), false);
  dof_descriptions_.assign(static_cast<std::size_t>(n_dofs), std::string());
  for (Index j = 0; j < n_dofs; ++j) {
    const Index q = kept[j];
    for (int k = 0; k < n_bodies_; ++k) {
      const std::string of =
          n_bodies_ == 1 ? "body" : body_name(k) + " (" + spec.bodies[k].name + ")";
      if (q == c.bounce[k]) dof_descriptions_[j] = n_bodies_ == 1 ? "the body's bounce" : "the bounce of " + of;
      if (q == c.pitch[k]) {
        dof_descriptions_[j] = n_bodies_ == 1 ? "the body's pitch" : "the pitch of " + of;
        dof_rotation_[j] = true;
      }
    }
    for (std::size_t i = 0; i < c.axle.size(); ++i)
      if (q == c.axle[i]) dof_descriptions_[j] = "axle " + std::to_string(i + 1);
  }
}

void Vehicle::check_stiffness(const std::string& source) const {
  // A mechanism (a body or a chain of bodies free to move without straining a spring) has a
  // singular K_v: refuse it by its smallest eigenvalue relative to the largest.
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(stiffness_, Eigen::EigenvaluesOnly);
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  if (!(eig.eigenvalues().minCoeff() > 1e-10 * largest))
    throw SpecError("vehicle.file", source,
                    "the vehicle is a mechanism: a body or a chain of hinged bodies can move "
                    "without straining a spring or a tyre (its stiffness matrix is singular); "
                    "every body needs axles, springs or hinges that hold its bounce and pitch. "
                    "Or its stiffnesses lie too far apart for double precision (the smallest "
                    "eigenvalue below 1e-10 of the largest, as with a tyre more than 1e9 times "
                    "its suspension)");
}

void Vehicle::set_static_loads(const Vector& weight, const std::vector<std::string>& axle_names,
                               const std::string& source) {
  // Static equilibrium under gravity on a rigid road: K_v x = gravity loads; the tyre loads are
  // then −k_t y_u (compression positive). Exact for any statically indeterminate layout.
  const Vector sag = stiffness_.ldlt().solve(weight);
  static_loads_.clear();
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    static_loads_.push_back(-wheels_[i].tyre_stiffness * sag[wheels_[i].dof]);
    if (!(static_loads_.back() > 0.0))
      throw SpecError("vehicle.file",
                      source + ": [" + axle_names[i] + "] static load " +
                          format_number(static_loads_.back()) + " N",
                      "every axle must carry a share of the weight at rest (this one would lift "
                      "off: move the centres of mass or the axles)");
  }
}

void Vehicle::assemble_matrices(const MultibodySpec& spec) {
  // A vehicle given as matrices: its DOFs are the matrices' rows, the tyres act on some of them.
  const MatrixModelSpec& m = *spec.matrices;
  const Index n = m.mass.rows();
  n_bodies_ = 0;
  mass_ = m.mass;
  suspension_damping_ = m.damping;
  suspension_stiffness_ = m.stiffness;
  stiffness_ = suspension_stiffness_;
  damping_ = suspension_damping_;
  coordinate_map_ = Matrix::Identity(n, n);
  std::vector<int> order(m.wheels.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return m.wheels[a].x > m.wheels[b].x; });
  const double x_front = m.wheels[order.front()].x;
  wheels_.clear();
  std::vector<std::string> wheel_names;
  std::vector<int> wheel_of_dof(static_cast<std::size_t>(n), -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const MatrixWheelSpec& w = m.wheels[order[i]];
    stiffness_(w.dof, w.dof) += w.tyre_stiffness;
    damping_(w.dof, w.dof) += w.tyre_damping;
    wheels_.push_back(Wheel{w.dof, x_front - w.x, m.mass(w.dof, w.dof),
                            m.stiffness(w.dof, w.dof), w.tyre_stiffness, w.tyre_damping});
    wheel_names.push_back("wheel." + w.name);
    wheel_of_dof[w.dof] = static_cast<int>(i);
  }
  // Gravity −g M r, r = 1 on the displacements and 0 on the rotations (about the centres of mass).
  Vector r = Vector::Ones(n);
  const auto is_pitch = [](const std::string& name) {
    return name.size() >= 6 && name.compare(name.size() - 6, 6, "_pitch") == 0;
  };
  for (Index j = 0; j < n; ++j)
    if (is_pitch(m.dof_names[j])) r[j] = 0.0;
  check_stiffness(spec.source);
  set_static_loads(-spec.gravity * (m.mass * r), wheel_names, spec.source);
  // Columns: a wheel's DOF is `axle<i>` (front first, as for every vehicle), the others keep
  // their names.
  coordinates_.clear();
  dof_rotation_.assign(static_cast<std::size_t>(n), false);
  dof_descriptions_.assign(static_cast<std::size_t>(n), std::string());
  for (Index j = 0; j < n; ++j) {
    VehicleCoordinate vc;
    const int wheel = wheel_of_dof[j];
    vc.name = wheel >= 0 ? "axle" + std::to_string(wheel + 1) : m.dof_names[j];
    vc.rotation = is_pitch(m.dof_names[j]);
    vc.axle = wheel;
    vc.dof = j;
    vc.row = Vector::Unit(n, j);
    dof_rotation_[j] = vc.rotation;
    dof_descriptions_[j] = "DOF " + m.dof_names[j] + (wheel >= 0 ? " (axle " + std::to_string(wheel + 1) + ")" : "");
    coordinates_.push_back(std::move(vc));
  }
  // Non-wheel DOFs first, then the axles front first (the order of every vehicle's columns).
  std::stable_partition(coordinates_.begin(), coordinates_.end(),
                        [](const VehicleCoordinate& c) { return c.axle < 0; });
  std::stable_sort(coordinates_.begin(), coordinates_.end(),
                   [](const VehicleCoordinate& a, const VehicleCoordinate& b) {
                     return (a.axle < 0 ? -1 : a.axle) < (b.axle < 0 ? -1 : b.axle);
                   });
}

std::vector<double> Vehicle::rigid_ground_frequencies_hz() const {
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(stiffness_, mass_, Eigen::EigenvaluesOnly);
  std::vector<double> f(static_cast<std::size_t>(n_dofs()));
  for (Index i = 0; i < n_dofs(); ++i) f[i] = std::sqrt(eig.eigenvalues()[i]) / (2 * M_PI);
  return f;
}

}  // namespace vbi
