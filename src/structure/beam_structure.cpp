#include "vbi/structure/beam_structure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "vbi/core/error.hpp"

namespace vbi {

BeamStructure::BeamStructure(const BeamSpec& spec) : spec_(spec) {
  validate(spec_);
  supports_ = spec_.effective_supports();
  const int n_per_span = spec_.elements_per_span;
  const double ej = spec_.youngs_modulus * spec_.second_moment_of_area;
  const double length = spec_.total_length();
  const double coincident = 1e-9 * length;  // a support this close to a node is at the node

  // Nodes span by span. A support inside a span splits it into pieces, each meshed with its
  // share of the span's elements (at least one), so that every support sits on a node.
  node_x_.push_back(0.0);
  bool split = false;
  double x0 = 0.0;
  const auto support_after = [](double x, const Support& s) { return x < s.x; };
  for (double span : spec_.span_lengths) {
    std::vector<double> breaks{x0};
    // The supports are ordered by x: those strictly inside the span are one run of them, found
    // by bisection, so that many spans and supports mesh in O(S log S), not O(S^2).
    for (auto s = std::upper_bound(supports_.begin(), supports_.end(), x0 + coincident,
                                   support_after);
         s != supports_.end() && s->x < x0 + span - coincident; ++s)
      breaks.push_back(s->x);
    breaks.push_back(x0 + span);
    split = split || breaks.size() > 2;
    for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
      const double a = breaks[p], b = breaks[p + 1];
      const int n = breaks.size() == 2
                        ? n_per_span
                        : std::max(1, static_cast<int>(std::lround(n_per_span * (b - a) / span)));
      for (int i = 1; i <= n; ++i) {
        // Exact end points of each piece; interior nodes equally spaced.
        node_x_.push_back(i == n ? b
                                 : (breaks.size() == 2 ? x0 + span * i / n : a + (b - a) * i / n));
        element_length_.push_back(node_x_.back() - node_x_[node_x_.size() - 2]);
      }
    }
    x0 += span;
  }
  uniform_ = !split && std::all_of(spec_.span_lengths.begin(), spec_.span_lengths.end(),
                                   [&](double s) { return s == spec_.span_lengths.front(); });

  // Bending stiffness and mass per length after damage (docs/theory.md §2.5).
  element_ej_.resize(element_length_.size());
  element_mu_.resize(element_length_.size());
  for (int e = 0; e < n_elements(); ++e) {
    element_ej_[e] =
        ej * element_factor(spec_.damage, spec_.stiffness_profile, node_x_[e], node_x_[e + 1]);
    element_mu_[e] = spec_.mass_per_length * element_factor(spec_.mass_damage, spec_.mass_profile,
                                                            node_x_[e], node_x_[e + 1]);
  }

  // The node of each support (supports are ordered and distinct, so nodes are too): the nearest
  // by bisection of the ordered nodes. |node - x| falls to the first node >= x and rises after
  // it, so the nearest is that node or the one before; on equal distances the leftmost, the node
  // a scan from the left would keep.
  std::vector<int>& support_node = support_node_;
  support_node.assign(supports_.size(), 0);
  for (std::size_t i = 0; i < supports_.size(); ++i) {
    const double x = supports_[i].x;
    const auto distance = [x](std::vector<double>::const_iterator node) {
      return std::abs(*node - x);
    };
    auto it = std::lower_bound(node_x_.cbegin(), node_x_.cend(), x);
    if (it == node_x_.cend() || (it != node_x_.cbegin() && distance(it - 1) <= distance(it))) --it;
    while (it != node_x_.cbegin() && distance(it - 1) == distance(it)) --it;
    support_node[i] = static_cast<int>(it - node_x_.cbegin());
  }

  // DOF map: a fixed direction removes its DOF; free and spring directions keep it.
  dof_map_.assign(2 * node_x_.size(), 0);
  for (std::size_t i = 0; i < supports_.size(); ++i) {
    if (supports_[i].vertical.kind == SupportCondition::Kind::fixed)
      dof_map_[2 * support_node[i]] = -1;
    if (supports_[i].rotational.kind == SupportCondition::Kind::fixed)
      dof_map_[2 * support_node[i] + 1] = -1;
  }
  int next = 0;
  for (int& d : dof_map_) d = (d == 0) ? next++ : -1;

  // The half-bandwidth of the free-DOF numbering: 3 along the axis (fewer where fixed DOFs drop
  // out), whatever the number of elements.
  Index b = 0;
  for (int e = 0; e < n_elements(); ++e)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        if (dof_map_[2 * e + r] >= 0 && dof_map_[2 * e + c] >= 0)
          b = std::max<Index>(b, std::abs(dof_map_[2 * e + r] - dof_map_[2 * e + c]));
  // Each matrix into a column band (its upper triangle, each entry summed from zero in the
  // sparse form's order), then by diagonals: one transient band at a time.
  for (const bool mass : {false, true}) {
    Band band(next, b);
    for_each_matrix_entry(mass, [&](int row, int col, double value) {
      if (row <= col) band.at(col - row, col) += value;
    });
    (mass ? mass_ : stiffness_) = BandDiagonals(band);
  }
}

template <class Visit>
void BeamStructure::for_each_matrix_entry(bool mass, const Visit& visit) const {
  for (int e = 0; e < n_elements(); ++e) {
    const Matrix4 ae = mass ? beam_element_mass(element_mu_[e], element_length_[e])
                            : beam_element_stiffness(element_ej_[e], element_length_[e]);
    int dofs[4];
    for (int k = 0; k < 4; ++k) dofs[k] = dof_map_[2 * e + k];
    for (int r = 0; r < 4; ++r) {
      if (dofs[r] < 0) continue;
      for (int c = 0; c < 4; ++c) {
        if (dofs[c] < 0) continue;
        visit(dofs[r], dofs[c], ae(r, c));
      }
    }
  }
  // Elastic supports: a spring to the ground on the node's DOF.
  if (!mass)
    for (std::size_t i = 0; i < supports_.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        const SupportCondition& c = k == 0 ? supports_[i].vertical : supports_[i].rotational;
        if (c.kind == SupportCondition::Kind::spring) {
          const int dof = dof_map_[2 * support_node_[i] + k];
          visit(dof, dof, c.stiffness);
        }
      }
}

SparseMatrix BeamStructure::assemble(bool mass) const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(16 * element_length_.size() + (mass ? 0 : 2 * supports_.size()));
  for_each_matrix_entry(
      mass, [&](int row, int col, double value) { triplets.emplace_back(row, col, value); });
  SparseMatrix matrix(n_dofs(), n_dofs());
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  matrix.makeCompressed();
  return matrix;
}

std::vector<double> BeamStructure::support_positions() const {
  std::vector<double> x;
  for (const Support& s : supports_) x.push_back(s.x);
  return x;
}

template <class Visit>
int BeamStructure::for_each_root_entry(const Visit& visit) const {
  for (int e = 0; e < n_elements(); ++e) {
    const Eigen::Matrix<double, 2, 4> ge =
        beam_element_stiffness_root(element_ej_[e], element_length_[e]);
    // Ascending free DOFs: the order a column-major sparse product visits them in.
    for (int k = 0; k < 4; ++k) {
      const int dof = dof_map_[2 * e + k];
      if (dof < 0) continue;
      for (int r = 0; r < 2; ++r)
        if (ge(r, k) != 0.0) visit(2 * e + r, dof, ge(r, k));
    }
  }
  // A spring k on a DOF adds k to K's diagonal: one row √k on that DOF.
  int row = 2 * n_elements();
  for (std::size_t i = 0; i < supports_.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      const SupportCondition& c = k == 0 ? supports_[i].vertical : supports_[i].rotational;
      if (c.kind == SupportCondition::Kind::spring)
        visit(row++, dof_map_[2 * support_node_[i] + k], std::sqrt(c.stiffness));
    }
  return row;
}

SparseMatrix BeamStructure::stiffness_root() const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(8 * element_length_.size() + 2 * supports_.size());
  const int rows = for_each_root_entry(
      [&](int row, int dof, double value) { triplets.emplace_back(row, dof, value); });
  SparseMatrix root(rows, n_dofs());
  root.setFromTriplets(triplets.begin(), triplets.end());
  root.makeCompressed();
  return root;
}

Vector BeamStructure::stiffness_root_product(const Vector& phi) const {
  int rows = 2 * n_elements();
  for (const Support& s : supports_)
    rows += (s.vertical.kind == SupportCondition::Kind::spring) +
            (s.rotational.kind == SupportCondition::Kind::spring);
  Vector g = Vector::Zero(rows);
  // Each row summed from zero in the sparse product's order: the same bits.
  for_each_root_entry([&](int row, int dof, double value) { g[row] += value * phi[dof]; });
  return g;
}

int BeamStructure::element_containing(double x) const {
  const int n = n_elements();
  if (uniform_) {
    const int e = static_cast<int>(std::floor(x / element_length_.front()));
    return std::clamp(e, 0, n - 1);
  }
  const auto it = std::upper_bound(node_x_.begin(), node_x_.end(), x);
  return std::clamp(static_cast<int>(it - node_x_.begin()) - 1, 0, n - 1);
}

BeamLocation BeamStructure::locate(double x) const {
  BeamLocation loc;
  if (!(x >= 0.0 && x <= length())) return loc;
  const int e = element_containing(x);
  const double a = element_length_[e];
  const double s = std::clamp(x - node_x_[e], 0.0, a);
  loc.on_beam = true;
  loc.element = e;
  for (int k = 0; k < 4; ++k) loc.dofs[k] = dof_map_[2 * e + k];
  loc.shape = hermite_shape_functions(s, a);
  loc.shape_slope = hermite_shape_derivatives(s, a);
  return loc;
}

SectionPoint BeamStructure::section_point(double x) const {
  if (!(x >= 0.0 && x <= length()))
    throw PreconditionError("BeamStructure::section", format_number(x),
                            "must lie on the deck [0, " + format_number(length()) + "] m");
  // The element to the right of a node (binary search, not the uniform shortcut, whose floor()
  // may land on either side of a node after rounding); a point within round-off of a node is
  // taken as the node.
  const double snap = 1e-9 * length();
  auto it = std::upper_bound(node_x_.begin(), node_x_.end(), x + snap);
  SectionPoint p;
  p.element = std::clamp(static_cast<int>(it - node_x_.begin()) - 1, 0, n_elements() - 1);
  p.length = element_length_[p.element];
  p.s = std::clamp(x - node_x_[p.element], 0.0, p.length);
  if (p.s <= snap) p.s = 0.0;
  if (p.length - p.s <= snap) p.s = p.length;
  return p;
}

BeamFunctional BeamStructure::section(double x, SectionQuantity q) const {
  return section(section_point(x), q);
}

BeamFunctional BeamStructure::section(const SectionPoint& point, SectionQuantity q) const {
  const int e = point.element;
  const double a = point.length, s = point.s;
  BeamFunctional f;
  for (int k = 0; k < 4; ++k) f.dofs[k] = dof_map_[2 * e + k];
  switch (q) {
    case SectionQuantity::deflection:
      f.weights = hermite_shape_functions(s, a);
      break;
    case SectionQuantity::rotation:
      f.weights = hermite_shape_derivatives(s, a);
      break;
    case SectionQuantity::curvature:
      f.weights = hermite_shape_second_derivatives(s, a);
      break;
    case SectionQuantity::moment:
      f.weights = element_ej_[e] * hermite_shape_second_derivatives(s, a);
      break;
    case SectionQuantity::shear:
      f.weights = element_ej_[e] * hermite_shape_third_derivatives(a);
      break;
  }
  return f;
}

}  // namespace vbi
