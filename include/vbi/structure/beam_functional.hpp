#pragma once
/// \file
/// A section quantity at one point of the deck as a linear functional of the free DOFs:
/// value = Σ_k weights[k]·u[dofs[k]] over the four DOFs [w1 θ1 w2 θ2] of the element holding the
/// point. Deflection, rotation, curvature, bending moment and shear of the Hermite element are all
/// of this form (docs/theory.md §2.6), so a sensor is evaluated by four multiply-adds a step, and
/// its static influence is one back-substitution with the functional as the load.

#include <array>

#include "vbi/structure/beam_element.hpp"

namespace vbi {

/// What a functional measures. Sign conventions (upward-positive deflection w): rotation w',
/// curvature w'' (positive when sagging), bending moment M = EJ w'' (sagging positive), shear
/// V = dM/dx = EJ w'''.
enum class SectionQuantity { deflection, rotation, curvature, moment, shear };

/// Where a section point lies: its element and local coordinate.
struct SectionPoint {
  int element = -1;     ///< 0-based
  double s = 0.0;       ///< local coordinate [m], 0 <= s <= length
  double length = 0.0;  ///< element length [m]
};

/// The part of the bending moment and the shear at local coordinate s that the element's cubic
/// field cannot hold when a point load P [N, downward] acts inside the element at local a: the
/// clamped–clamped element under that load (the nodal values of the Hermite solution are exact,
/// so the exact field in the element is the cubic interpolant plus this particular solution).
///   M_p(s) = −P a b²/ℓ² + R s − P⟨s − a⟩,  V_p(s) = R − P·[s > a],  R = P b²(3a + b)/ℓ³,
/// b = ℓ − a; sagging moment positive, V = dM/dx. docs/theory.md §2.6.
double clamped_point_load_moment(double load, double a, double s, double length);
double clamped_point_load_shear(double load, double a, double s, double length);

struct BeamFunctional {
  std::array<int, 4> dofs{-1, -1, -1, -1};  ///< free-DOF index of [w1 θ1 w2 θ2], -1 if constrained
  Vector4 weights = Vector4::Zero();         ///< per DOF, in the quantity's unit per DOF unit

  /// The quantity for a free-DOF vector u (or its rates).
  template <class V>
  double apply(const V& u) const {
    double sum = 0.0;
    for (int k = 0; k < 4; ++k)
      if (dofs[k] >= 0) sum += weights[k] * u[dofs[k]];
    return sum;
  }
  /// f += scale·weights (the functional as a load vector).
  template <class V>
  void scatter(double scale, V&& f) const {
    for (int k = 0; k < 4; ++k)
      if (dofs[k] >= 0) f[dofs[k]] += scale * weights[k];
  }
};

}  // namespace vbi
