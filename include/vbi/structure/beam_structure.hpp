#pragma once
/// \file
/// The bridge: a beam mesh assembled once into sparse mass and stiffness matrices over the free
/// DOFs (fixed support directions eliminated, not penalised; elastic supports added as springs on
/// the diagonal). Immutable after construction, so one object can be shared read-only by every
/// thread of an ensemble.

#include <vector>

#include "vbi/linalg/sparse.hpp"
#include "vbi/structure/beam_functional.hpp"
#include "vbi/structure/beam_location.hpp"
#include "vbi/structure/beam_spec.hpp"

namespace vbi {

class BeamStructure {
 public:
  /// Builds the mesh and assembles M and K. Throws SpecError for an invalid spec.
  explicit BeamStructure(const BeamSpec& spec);

  Index n_dofs() const { return mass_.rows(); }                 ///< free DOFs
  const SparseMatrix& mass() const { return mass_; }            ///< M [kg, kg m, kg m^2]
  const SparseMatrix& stiffness() const { return stiffness_; }  ///< K [N/m, N, N m]
  const BeamSpec& spec() const { return spec_; }
  /// G with Gᵀ G = K (one row per independent element deformation, and one per spring support
  /// when there are any), assembled on demand and not stored: the well-conditioned form of K that
  /// the modal analysis of fine meshes needs (beam_element_stiffness_root). Every term added to K
  /// must add its rows here too; tests/structure/beam_structure_test.cpp checks Gᵀ G = K.
  SparseMatrix stiffness_root() const;

  double length() const { return node_x_.back(); }  ///< total length [m]
  int n_elements() const { return static_cast<int>(element_length_.size()); }
  int n_nodes() const { return static_cast<int>(node_x_.size()); }
  const std::vector<double>& node_positions() const { return node_x_; }  ///< [m]
  /// The supports in use (BeamSpec::effective_supports), ordered by x, damage applied.
  const std::vector<Support>& supports() const { return supports_; }
  /// Positions of the supports [m], ordered.
  std::vector<double> support_positions() const;
  /// Bending stiffness of element e after damage [N m^2].
  double element_bending_stiffness(int e) const { return element_ej_[e]; }
  /// Mass per length of element e after damage [kg/m].
  double element_mass_per_length(int e) const { return element_mu_[e]; }
  /// Free-DOF index of node n's deflection (k = 0) or rotation (k = 1); -1 if constrained.
  int free_dof(int node, int k) const { return dof_map_[2 * node + k]; }

  /// The location vector at x [m]. Off the bridge (x < 0 or x > length) it is all zero.
  /// O(1) for uniform meshes (all elements equal), binary search otherwise.
  BeamLocation locate(double x) const;

  /// Quantity `q` at x [m] on the deck as a functional of the free DOFs (docs/theory.md §2.6).
  /// At a node the element on its right is used (on its left at the deck's right end), so the
  /// shear just right of a support includes that support's reaction. Precondition 0 <= x <= L.
  BeamFunctional section(double x, SectionQuantity q) const;
  /// The element and local coordinate section() uses at x.
  SectionPoint section_point(double x) const;
  /// Quantity `q` at a point already located (section(x, q) = section(section_point(x), q)).
  BeamFunctional section(const SectionPoint& point, SectionQuantity q) const;

 private:
  int element_containing(double x) const;

  BeamSpec spec_;
  std::vector<Support> supports_;
  std::vector<int> support_node_;       ///< the node of each support
  std::vector<double> node_x_;          ///< [m]
  std::vector<double> element_length_;  ///< [m]
  std::vector<double> element_ej_;      ///< [N m^2]
  std::vector<double> element_mu_;      ///< [kg/m]
  std::vector<int> dof_map_;            ///< global DOF (2 per node) -> free DOF or -1
  bool uniform_ = false;
  SparseMatrix mass_;
  SparseMatrix stiffness_;
};

}  // namespace vbi
