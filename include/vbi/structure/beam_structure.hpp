#pragma once
/// \file
/// The bridge: a beam mesh assembled once into sparse mass and stiffness matrices over the free
/// DOFs (support deflections eliminated, not penalised). Immutable after construction, so one
/// object can be shared read-only by every thread of an ensemble.

#include <vector>

#include "vbi/linalg/sparse.hpp"
#include "vbi/structure/beam_location.hpp"
#include "vbi/structure/beam_spec.hpp"

namespace vbi {

class BeamStructure {
 public:
  /// Builds the mesh and assembles M and K. Throws InputError for an invalid spec.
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
  const std::vector<double>& node_positions() const { return node_x_; }        ///< [m]
  const std::vector<double>& support_positions() const { return support_x_; }  ///< [m]
  /// Bending stiffness of element e after damage [N m^2].
  double element_bending_stiffness(int e) const { return element_ej_[e]; }
  /// Free-DOF index of node n's deflection (k = 0) or rotation (k = 1); -1 if constrained.
  int free_dof(int node, int k) const { return dof_map_[2 * node + k]; }

  /// The location vector at x [m]. Off the bridge (x < 0 or x > length) it is all zero.
  /// O(1) for uniform meshes (all spans equal), binary search otherwise.
  BeamLocation locate(double x) const;

 private:
  int element_containing(double x) const;

  BeamSpec spec_;
  std::vector<double> node_x_;          ///< [m]
  std::vector<double> support_x_;       ///< [m]
  std::vector<double> element_length_;  ///< [m]
  std::vector<double> element_ej_;      ///< [N m^2]
  std::vector<int> dof_map_;            ///< global DOF (2 per node) -> free DOF or -1
  bool uniform_ = false;
  SparseMatrix mass_;
  SparseMatrix stiffness_;
};

}  // namespace vbi
