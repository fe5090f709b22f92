#pragma once
/// \file
/// The 2-node Euler–Bernoulli (Hermite) beam element, DOFs [w1, θ1, w2, θ2] (deflection upward
/// positive [m], rotation [rad]). Pure functions returning fixed-size matrices by value: no scratch
/// storage, so they are safe to call from any number of threads. docs/theory.md §2.1.

#include <Eigen/Dense>

namespace vbi {

using Matrix4 = Eigen::Matrix<double, 4, 4>;
using Vector4 = Eigen::Matrix<double, 4, 1>;

/// Element stiffness K_e = EJ/a³ [12 6a -12 6a; ...] [N/m, N, N m].
/// \param bending_stiffness EJ [N m^2], > 0
/// \param length a [m], > 0
Matrix4 beam_element_stiffness(double bending_stiffness, double length);

/// A square root of the element stiffness, G_e with G_eᵀ G_e = K_e [√(N m)·(1/m, -)]: the two
/// rows are the element's independent deformations, weighted so that ½ uᵀK_e u = ½ |G_e u|²:
///   g1 = √(EJ/a) (θ2 − θ1)                       (mean curvature × √(EJ a)),
///   g2 = √(12 EJ/a³) (w2 − w1 − a (θ1 + θ2)/2)   (chord rotation minus mean rotation).
/// A rigid-body motion gives exactly g = 0 here, whereas K_e u loses it to cancellation of
/// O(EJ/a³) terms; that is why the modal analysis of fine meshes works from G (docs/theory.md).
Eigen::Matrix<double, 2, 4> beam_element_stiffness_root(double bending_stiffness, double length);

/// Consistent element mass M_e = μ a/420 [156 22a 54 -13a; ...] [kg, kg m, kg m^2].
/// \param mass_per_length μ [kg/m], > 0
/// \param length a [m], > 0
Matrix4 beam_element_mass(double mass_per_length, double length);

/// Hermite shape functions N1..N4 at local coordinate s ∈ [0, a] [-, m, -, m].
Vector4 hermite_shape_functions(double s, double length);

/// Their derivatives dN/dx at s [1/m, -, 1/m, -] (the slope of the deflected beam is dN·u_e).
Vector4 hermite_shape_derivatives(double s, double length);

/// Second derivatives d²N/dx² at s [1/m², 1/m, 1/m², 1/m] (the curvature is N''·u_e, linear along
/// the element).
Vector4 hermite_shape_second_derivatives(double s, double length);

/// Third derivatives d³N/dx³ [1/m³, 1/m², 1/m³, 1/m²], constant along the element.
Vector4 hermite_shape_third_derivatives(double length);

}  // namespace vbi
