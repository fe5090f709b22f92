// Element kernels: symmetry, rigid-body null space, total mass, shape-function properties
// (docs/theory.md §2.1).
#include "vbi/structure/beam_element.hpp"

#include <catch2/catch.hpp>

using namespace vbi;

TEST_CASE("element stiffness and mass are symmetric", "[structure]") {
  const Matrix4 k = beam_element_stiffness(1.8e10, 0.75);
  const Matrix4 m = beam_element_mass(28125, 0.75);
  CHECK((k - k.transpose()).norm() == 0.0);
  CHECK((m - m.transpose()).norm() == 0.0);
}

TEST_CASE("rigid-body motions lie in the null space of the element stiffness", "[structure]") {
  const double a = 0.75;
  const Matrix4 k = beam_element_stiffness(1.8e10, a);
  const Vector4 translation(1, 0, 1, 0);
  const Vector4 rotation(-a / 2, 1, a / 2, 1);  // w = x - a/2, θ = 1
  CHECK((k * translation).norm() <= 1e-12 * k.norm());
  CHECK((k * rotation).norm() <= 1e-12 * k.norm());
}

TEST_CASE("consistent mass carries the total mass mu*a in translation", "[structure]") {
  const double mu = 28125, a = 0.75;
  const Matrix4 m = beam_element_mass(mu, a);
  const Vector4 translation(1, 0, 1, 0);
  CHECK(translation.dot(m * translation) == Approx(mu * a).epsilon(1e-14));
}

TEST_CASE("Hermite shape functions: partition of unity, exact linear and cubic fields",
          "[structure]") {
  const double a = 0.75;
  for (double s : {0.0, 0.1, 0.3, 0.375, 0.6, 0.75}) {
    const Vector4 n = hermite_shape_functions(s, a);
    const Vector4 dn = hermite_shape_derivatives(s, a);
    CHECK(n[0] + n[2] == Approx(1.0).epsilon(1e-14));
    // Linear field w = 2 + 3x: nodal values [2, 3, 2 + 3a, 3].
    const Vector4 linear(2, 3, 2 + 3 * a, 3);
    CHECK(n.dot(linear) == Approx(2 + 3 * s).epsilon(1e-13));
    CHECK(dn.dot(linear) == Approx(3.0).epsilon(1e-13));
    // Cubic field w = x^3 - x^2 + 0.5: w' = 3x^2 - 2x.
    const auto w = [](double x) { return x * x * x - x * x + 0.5; };
    const auto dw = [](double x) { return 3 * x * x - 2 * x; };
    const Vector4 cubic(w(0), dw(0), w(a), dw(a));
    CHECK(n.dot(cubic) == Approx(w(s)).margin(1e-14));
    CHECK(dn.dot(cubic) == Approx(dw(s)).margin(1e-13));
  }
}
