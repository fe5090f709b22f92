#include "vbi/structure/beam_structure.hpp"

#include <algorithm>
#include <cmath>

namespace vbi {

BeamStructure::BeamStructure(const BeamSpec& spec) : spec_(spec) {
  validate(spec_);
  const int n_per_span = spec_.elements_per_span;
  const double ej = spec_.youngs_modulus * spec_.second_moment_of_area;

  // Nodes: span by span; a support at the first node and at the end of every span.
  node_x_.push_back(0.0);
  support_x_.push_back(0.0);
  std::vector<int> support_nodes{0};
  double x0 = 0.0;
  for (double span : spec_.span_lengths) {
    for (int i = 1; i <= n_per_span; ++i) {
      // Exact end points of each span; interior nodes equally spaced.
      node_x_.push_back(i == n_per_span ? x0 + span : x0 + span * i / n_per_span);
      element_length_.push_back(node_x_.back() - node_x_[node_x_.size() - 2]);
    }
    x0 += span;
    support_nodes.push_back(static_cast<int>(node_x_.size()) - 1);
    support_x_.push_back(node_x_.back());
  }
  uniform_ = std::all_of(spec_.span_lengths.begin(), spec_.span_lengths.end(),
                         [&](double s) { return s == spec_.span_lengths.front(); });

  // Bending stiffness, with damage on the elements whose centre lies in a range.
  element_ej_.assign(element_length_.size(), ej);
  for (int e = 0; e < n_elements(); ++e) {
    const double centre = 0.5 * (node_x_[e] + node_x_[e + 1]);
    for (const DamageRange& d : spec_.damage)
      if (centre >= d.x_begin && centre <= d.x_end) element_ej_[e] *= d.stiffness_factor;
  }

  // DOF map: pinned supports remove the deflection DOF; rotations stay free.
  dof_map_.assign(2 * node_x_.size(), 0);
  for (int n : support_nodes) dof_map_[2 * n] = -1;
  int next = 0;
  for (int& d : dof_map_) d = (d == 0) ? next++ : -1;

  // Assembly by triplets (Eigen sums duplicates), then compression.
  std::vector<Eigen::Triplet<double>> k_triplets, m_triplets;
  k_triplets.reserve(16 * element_length_.size());
  m_triplets.reserve(16 * element_length_.size());
  for (int e = 0; e < n_elements(); ++e) {
    const Matrix4 ke = beam_element_stiffness(element_ej_[e], element_length_[e]);
    const Matrix4 me = beam_element_mass(spec_.mass_per_length, element_length_[e]);
    int dofs[4];
    for (int k = 0; k < 4; ++k) dofs[k] = dof_map_[2 * e + k];
    for (int r = 0; r < 4; ++r) {
      if (dofs[r] < 0) continue;
      for (int c = 0; c < 4; ++c) {
        if (dofs[c] < 0) continue;
        k_triplets.emplace_back(dofs[r], dofs[c], ke(r, c));
        m_triplets.emplace_back(dofs[r], dofs[c], me(r, c));
      }
    }
  }
  stiffness_.resize(next, next);
  mass_.resize(next, next);
  stiffness_.setFromTriplets(k_triplets.begin(), k_triplets.end());
  mass_.setFromTriplets(m_triplets.begin(), m_triplets.end());
  stiffness_.makeCompressed();
  mass_.makeCompressed();
}

SparseMatrix BeamStructure::stiffness_root() const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(8 * element_length_.size());
  for (int e = 0; e < n_elements(); ++e) {
    const Eigen::Matrix<double, 2, 4> ge =
        beam_element_stiffness_root(element_ej_[e], element_length_[e]);
    for (int k = 0; k < 4; ++k) {
      const int dof = dof_map_[2 * e + k];
      if (dof < 0) continue;
      for (int r = 0; r < 2; ++r)
        if (ge(r, k) != 0.0) triplets.emplace_back(2 * e + r, dof, ge(r, k));
    }
  }
  SparseMatrix root(2 * n_elements(), n_dofs());
  root.setFromTriplets(triplets.begin(), triplets.end());
  root.makeCompressed();
  return root;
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

}  // namespace vbi
