#pragma once
/// \file
/// Where a point on the bridge sits in the finite-element mesh: the "location vector" of the
/// vehicle–bridge coupling. The deflection under a wheel is w(x) = N(x)·u_e, its slope
/// w'(x) = N'(x)·u_e, and a point force P there has the consistent nodal load P·N(x).

#include <array>

#include "vbi/structure/beam_element.hpp"

namespace vbi {

struct BeamLocation {
  bool on_beam = false;                     ///< false: off the bridge (N = 0)
  int element = -1;                         ///< element index, -1 off the bridge
  std::array<int, 4> dofs{-1, -1, -1, -1};  ///< free-DOF index of [w1 θ1 w2 θ2], -1 if constrained
  Vector4 shape = Vector4::Zero();          ///< N(x) [-, m, -, m]
  Vector4 shape_slope = Vector4::Zero();    ///< N'(x) = dN/dx [1/m, -, 1/m, -]

  /// N(x)·u: deflection at the point [m] for a free-DOF vector u.
  template <class V>
  double interpolate(const V& u) const {
    double sum = 0.0;
    for (int k = 0; k < 4; ++k)
      if (dofs[k] >= 0) sum += shape[k] * u[dofs[k]];
    return sum;
  }
  /// N'(x)·u: slope at the point [-].
  template <class V>
  double interpolate_slope(const V& u) const {
    double sum = 0.0;
    for (int k = 0; k < 4; ++k)
      if (dofs[k] >= 0) sum += shape_slope[k] * u[dofs[k]];
    return sum;
  }
  /// f += scale·N(x) (a point force `scale` [N] added to the nodal load vector f).
  template <class V>
  void scatter(double scale, V&& f) const {
    for (int k = 0; k < 4; ++k)
      if (dofs[k] >= 0) f[dofs[k]] += scale * shape[k];
  }
  /// f += scale·N'(x).
  template <class V>
  void scatter_slope(double scale, V&& f) const {
    for (int k = 0; k < 4; ++k)
      if (dofs[k] >= 0) f[dofs[k]] += scale * shape_slope[k];
  }
};

}  // namespace vbi
