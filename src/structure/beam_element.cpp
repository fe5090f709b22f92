#include "vbi/structure/beam_element.hpp"

#include <cmath>

#include "vbi/structure/beam_functional.hpp"

namespace vbi {

Matrix4 beam_element_stiffness(double bending_stiffness, double length) {
  const double a = length;
  Matrix4 k;
  k << 12, 6 * a, -12, 6 * a,               //
      6 * a, 4 * a * a, -6 * a, 2 * a * a,  //
      -12, -6 * a, 12, -6 * a,              //
      6 * a, 2 * a * a, -6 * a, 4 * a * a;
  return (bending_stiffness / (a * a * a)) * k;
}

Eigen::Matrix<double, 2, 4> beam_element_stiffness_root(double bending_stiffness, double length) {
  const double a = length;
  const double d = std::sqrt(bending_stiffness / a),
               c = std::sqrt(12.0 * bending_stiffness / (a * a * a));
  Eigen::Matrix<double, 2, 4> g;
  g << 0.0, -d, 0.0, d,  //
      -c, -0.5 * a * c, c, -0.5 * a * c;
  return g;
}

Matrix4 beam_element_mass(double mass_per_length, double length) {
  const double a = length;
  Matrix4 m;
  m << 156, 22 * a, 54, -13 * a,              //
      22 * a, 4 * a * a, 13 * a, -3 * a * a,  //
      54, 13 * a, 156, -22 * a,               //
      -13 * a, -3 * a * a, -22 * a, 4 * a * a;
  return (mass_per_length * a / 420.0) * m;
}

Vector4 hermite_shape_functions(double s, double length) {
  const double a = length;
  const double a2 = a * a, a3 = a2 * a;
  const double r = a - s;
  return Vector4((a + 2 * s) * r * r / a3, s * r * r / a2, s * s * (3 * a - 2 * s) / a3,
                 -s * s * r / a2);
}

Vector4 hermite_shape_derivatives(double s, double length) {
  const double a = length;
  const double a2 = a * a, a3 = a2 * a;
  // d/ds of the four functions above.
  return Vector4(6 * s * (s - a) / a3, (a - s) * (a - 3 * s) / a2, 6 * s * (a - s) / a3,
                 s * (3 * s - 2 * a) / a2);
}

Vector4 hermite_shape_second_derivatives(double s, double length) {
  const double a = length;
  const double a2 = a * a, a3 = a2 * a;
  return Vector4((12 * s - 6 * a) / a3, (6 * s - 4 * a) / a2, (6 * a - 12 * s) / a3,
                 (6 * s - 2 * a) / a2);
}

Vector4 hermite_shape_third_derivatives(double length) {
  const double a = length;
  const double a2 = a * a, a3 = a2 * a;
  return Vector4(12 / a3, 6 / a2, -12 / a3, 6 / a2);
}

double clamped_point_load_moment(double load, double a, double s, double length) {
  const double b = length - a;
  const double reaction = load * b * b * (3 * a + b) / (length * length * length);
  return -load * a * b * b / (length * length) + reaction * s - (s > a ? load * (s - a) : 0.0);
}

double clamped_point_load_shear(double load, double a, double s, double length) {
  const double b = length - a;
  const double reaction = load * b * b * (3 * a + b) / (length * length * length);
  return reaction - (s > a ? load : 0.0);
}

}  // namespace vbi
