#pragma once
/// \file
/// The bridge: a beam mesh assembled once into the mass and stiffness matrices over the free DOFs
/// (fixed support directions eliminated, not penalised; elastic supports added as springs on the
/// diagonal). Immutable after construction, so one object can be shared read-only by every thread
/// of an ensemble.
///
/// The DOFs run along the axis, so M and K are held as bands by diagonals (half-bandwidth 3,
/// 32 B a DOF each) and nothing else: a sparse copy with its index arrays would cost 88 B a DOF
/// each, which a 10⁶-DOF bridge's memory could not afford. The time loop's force
/// product (BandBridgeSolver) and the modal analysis read these same arrays; code that needs the
/// sparse form (the general paths, CHOLMOD, the dense solvers of small meshes) assembles it on
/// demand.

#include <vector>

#include "vbi/linalg/band.hpp"
#include "vbi/linalg/sparse.hpp"
#include "vbi/structure/beam_functional.hpp"
#include "vbi/structure/beam_location.hpp"
#include "vbi/structure/beam_spec.hpp"

namespace vbi {

class BeamStructure {
 public:
  /// Builds the mesh and assembles M and K. Throws SpecError for an invalid spec.
  explicit BeamStructure(const BeamSpec& spec);

  Index n_dofs() const { return mass_.n(); }  ///< free DOFs
  /// M [kg, kg m, kg m^2] and K [N/m, N, N m] by diagonals (at(d, j) = A(j − d, j)).
  const BandDiagonals& mass_band() const { return mass_; }
  const BandDiagonals& stiffness_band() const { return stiffness_; }
  /// M and K as sparse matrices (full symmetric storage, the elements' own pattern, the same
  /// values as the bands to the bit), assembled on each call: O(n) time and memory.
  SparseMatrix mass() const { return assemble(true); }
  SparseMatrix stiffness() const { return assemble(false); }
  const BeamSpec& spec() const { return spec_; }
  /// G with Gᵀ G = K (one row per independent element deformation, and one per spring support
  /// when there are any), assembled on demand and not stored: the well-conditioned form of K that
  /// the modal analysis of fine meshes needs (beam_element_stiffness_root). Every term added to K
  /// must add its rows here too; tests/structure/beam_structure_test.cpp checks Gᵀ G = K.
  SparseMatrix stiffness_root() const;
  /// G φ without forming G (element by element, then the springs): the same products summed in
  /// the same order as stiffness_root() * phi, so the same bits. The Rayleigh quotients of the
  /// modal analysis use it where G (~100 B a DOF while assembled) would set the memory peak.
  Vector stiffness_root_product(const Vector& phi) const;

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
  /// Calls visit(row, free DOF, value) for every nonzero of G (stiffness_root's order: elements,
  /// then springs); returns the number of rows.
  template <class Visit>
  int for_each_root_entry(const Visit& visit) const;
  /// Calls visit(row, column, value) for every element matrix entry of M (`mass`) or K on free
  /// DOFs, element by element, then K's springs: the one order both the bands and the sparse
  /// forms are summed in, so that they hold the same bits.
  template <class Visit>
  void for_each_matrix_entry(bool mass, const Visit& visit) const;
  /// M or K by triplets (Eigen sums an entry's duplicates in the order they were added).
  SparseMatrix assemble(bool mass) const;

  BeamSpec spec_;
  std::vector<Support> supports_;
  std::vector<int> support_node_;       ///< the node of each support
  std::vector<double> node_x_;          ///< [m]
  std::vector<double> element_length_;  ///< [m]
  std::vector<double> element_ej_;      ///< [N m^2]
  std::vector<double> element_mu_;      ///< [kg/m]
  std::vector<int> dof_map_;            ///< global DOF (2 per node) -> free DOF or -1
  bool uniform_ = false;
  BandDiagonals mass_;
  BandDiagonals stiffness_;
};

}  // namespace vbi
