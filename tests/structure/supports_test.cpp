// Supports, damage factors and section functionals of the beam (docs/theory.md §2.4–2.6).
#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/structure/beam_structure.hpp"

using namespace vbi;

namespace {
const SupportCondition fixed = SupportCondition::fixed(), free_ = SupportCondition::free();

std::string refusal(const BeamSpec& spec) {
  try {
    validate(spec);
  } catch (const SpecError& e) {
    return with_key(e).what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("default supports are the pinned continuous beam, mesh and DOFs unchanged",
          "[structure][supports]") {
  BeamSpec explicit_pins;
  explicit_pins.span_lengths = {10, 12};
  explicit_pins.elements_per_span = 8;
  BeamSpec implicit = explicit_pins;
  explicit_pins.supports = {{0, fixed, free_}, {10, fixed, free_}, {22, fixed, free_}};
  const BeamStructure a(implicit), b(explicit_pins);
  CHECK(a.n_dofs() == 2 * 17 - 3);
  CHECK(a.node_positions() == b.node_positions());
  CHECK((Matrix(a.stiffness()) - Matrix(b.stiffness())).norm() == 0.0);
  CHECK(a.support_positions() == std::vector<double>{0, 10, 22});
}

TEST_CASE("a support inside a span puts a node there and shares the span's elements",
          "[structure][supports]") {
  BeamSpec spec;  // 15 m, 20 elements
  spec.supports = {{0, fixed, free_}, {6.1, fixed, free_}, {15, fixed, free_}};
  const BeamStructure beam(spec);
  const auto& x = beam.node_positions();
  CHECK(std::find(x.begin(), x.end(), 6.1) != x.end());
  // 6.1/15 of 20 elements = 8.13 -> 8, and 8.9/15 of 20 = 11.87 -> 12.
  CHECK(beam.n_elements() == 20);
  CHECK(x[8] == 6.1);
  // The deflection DOF at 6.1 m is constrained, its rotation is free.
  CHECK(beam.free_dof(8, 0) == -1);
  CHECK(beam.free_dof(8, 1) >= 0);
}

TEST_CASE("many spans and supports: each support on its node, a support near a node on it",
          "[structure][supports]") {
  BeamSpec spec;
  spec.span_lengths.assign(10000, 10.0);
  spec.elements_per_span = 2;
  const BeamStructure beam(spec);
  CHECK(beam.n_elements() == 20000);
  const std::vector<double> supports = beam.support_positions();
  REQUIRE(supports.size() == 10001);
  for (std::size_t i = 0; i < supports.size(); i += 997) {
    INFO("support " << i);
    const int node = static_cast<int>(2 * i);
    CHECK(beam.node_positions()[node] == supports[i]);
    CHECK(beam.free_dof(node, 0) == -1);
    CHECK(beam.free_dof(node, 1) >= 0);
  }
  // A support within the coincidence tolerance (1e-9 of the length) of a node goes on that node.
  BeamSpec near;  // 15 m, 20 elements of 0.75 m
  near.supports = {{0, fixed, free_}, {7.5 + 1e-12, fixed, free_}, {15, fixed, free_}};
  const BeamStructure on_node(near);
  CHECK(on_node.n_elements() == 20);
  CHECK(on_node.free_dof(10, 0) == -1);
}

TEST_CASE("springs add their stiffness on the support's DOF", "[structure][supports]") {
  BeamSpec pinned;
  BeamSpec sprung = pinned;
  sprung.supports = {{0, SupportCondition::spring(2e9), SupportCondition::spring(5e8)},
                     {15, fixed, free_}};
  const BeamStructure a(pinned), b(sprung);
  REQUIRE(b.n_dofs() == a.n_dofs() + 1);  // the left deflection is free now
  const int w0 = b.free_dof(0, 0), r0 = b.free_dof(0, 1);
  const double element_k = 12 * 3.5e10 * 0.5273 / std::pow(0.75, 3);
  CHECK(b.stiffness().coeff(w0, w0) == Approx(element_k + 2e9).epsilon(1e-14));
  const double element_r = 4 * 3.5e10 * 0.5273 / 0.75;
  CHECK(b.stiffness().coeff(r0, r0) == Approx(element_r + 5e8).epsilon(1e-14));
  // Support damage halves the vertical spring.
  sprung.support_damage = {{1, false, 0.5}};
  const BeamStructure c(sprung);
  CHECK(c.stiffness().coeff(w0, w0) == Approx(element_k + 1e9).epsilon(1e-14));
  CHECK(c.supports().front().vertical.stiffness == 1e9);
}

TEST_CASE("mechanisms and bad supports are refused naming bridge.supports",
          "[structure][supports]") {
  BeamSpec s;
  s.supports = {{7.5, fixed, free_}};  // one pin: rotates about it
  CHECK_THAT(refusal(s), Catch::StartsWith("bridge.supports") && Catch::Contains("mechanism"));
  s.supports = {{0, free_, SupportCondition::spring(1e9)}, {15, free_, fixed}};  // slides
  CHECK_THAT(refusal(s), Catch::Contains("mechanism"));
  s.supports = {{0, SupportCondition::spring(1e6), free_},
                {15, SupportCondition::spring(1e6), free_}};
  CHECK(refusal(s) == "accepted");  // a beam on two springs is held
  s.supports = {{0, fixed, fixed}};
  CHECK(refusal(s) == "accepted");  // a cantilever
  s.supports = {{0, fixed, free_}, {1e-12, fixed, fixed}};
  CHECK_THAT(refusal(s), Catch::Contains("two supports at one point"));
  s.supports = {{0, fixed, free_}, {16, fixed, free_}};
  CHECK_THAT(refusal(s), Catch::Contains("on the deck"));
  s.supports = {};
  s.support_damage = {{1, false, 0.5}};
  CHECK_THAT(refusal(s), Catch::StartsWith("bridge.support_damage") && Catch::Contains("spring"));
}

TEST_CASE("damage factors: overlap fraction on partly covered elements, profile means",
          "[structure][damage]") {
  // Elements of 0.75 m: [6.75, 7.5] is 80 % inside [6.9, 7.5], [7.5, 8.25] wholly outside.
  CHECK(element_factor({{6.9, 7.5, 0.5}}, {}, 6.75, 7.5) == Approx(1 - 0.5 * 0.8).epsilon(1e-14));
  CHECK(element_factor({{6.9, 7.5, 0.5}}, {}, 7.5, 8.25) == 1.0);
  CHECK(element_factor({{6.0, 9.0, 0.5}}, {}, 6.75, 7.5) == 0.5);
  // Two ranges over one element multiply.
  CHECK(element_factor({{6, 9, 0.5}, {7, 8, 0.8}}, {}, 7.5, 8.25) ==
        Approx(0.5 * (1 - 0.2 * 0.5 / 0.75)).epsilon(1e-14));
  // A piecewise-linear profile: the element gets its exact mean.
  FactorProfile p;
  p.x = {0, 5, 15};
  p.factor = {1.0, 0.6, 1.0};
  CHECK(p.mean(1, 2) == Approx(1 - 0.4 * 1.5 / 5).epsilon(1e-14));  // linear: the midpoint value
  // Across the kink at 5 m: ∫_4^6 = ∫_4^5 (0.68 → 0.6) + ∫_5^6 (0.6 → 0.64).
  CHECK(p.mean(4, 6) == Approx((0.5 * (0.68 + 0.6) + 0.5 * (0.6 + 0.64)) / 2).epsilon(1e-14));
  // In the assembled beam: EJ and mu per element.
  BeamSpec spec;
  spec.damage = {{6.9, 7.5, 0.5}};
  spec.mass_damage = {{0, 0.75, 2.0}};
  const BeamStructure beam(spec);
  CHECK(beam.element_bending_stiffness(9) == Approx(3.5e10 * 0.5273 * 0.6).epsilon(1e-14));
  CHECK(beam.element_mass_per_length(0) == 2 * 28125.0);
  CHECK(beam.element_mass_per_length(1) == 28125.0);
}

TEST_CASE("section functionals recover exact cubic fields: rotation, curvature, moment, shear",
          "[structure][sections]") {
  // Nodal values of w(x) = x^3 - 2 x^2 on the free DOFs of a (cantilever) mesh: every Hermite
  // element reproduces a cubic exactly, so w', w'', EJ w'' and EJ w''' are exact anywhere.
  BeamSpec spec;
  spec.supports = {{0, fixed, fixed}};
  const BeamStructure beam(spec);
  const auto w = [](double x) { return x * x * x - 2 * x * x; };
  const auto dw = [](double x) { return 3 * x * x - 4 * x; };
  Vector u = Vector::Zero(beam.n_dofs());
  for (int n = 0; n < beam.n_nodes(); ++n) {
    const double x = beam.node_positions()[n];
    if (beam.free_dof(n, 0) >= 0) u[beam.free_dof(n, 0)] = w(x);
    if (beam.free_dof(n, 1) >= 0) u[beam.free_dof(n, 1)] = dw(x);
  }
  const double ej = 3.5e10 * 0.5273;
  for (double x : {0.0, 0.3, 0.75, 7.5, 9.99, 15.0}) {
    INFO("x = " << x);
    CHECK(beam.section(x, SectionQuantity::deflection).apply(u) == Approx(w(x)).margin(1e-9));
    CHECK(beam.section(x, SectionQuantity::rotation).apply(u) == Approx(dw(x)).margin(1e-9));
    CHECK(beam.section(x, SectionQuantity::curvature).apply(u) == Approx(6 * x - 4).margin(1e-9));
    CHECK(beam.section(x, SectionQuantity::moment).apply(u) ==
          Approx(ej * (6 * x - 4)).epsilon(1e-10).margin(1e-6 * ej));
    CHECK(beam.section(x, SectionQuantity::shear).apply(u) == Approx(6 * ej).epsilon(1e-8));
  }
}

TEST_CASE("clamped-element load part: fixed-end moments and equilibrium", "[structure][sections]") {
  const double p = 1000, l = 2.0, a = 0.5, b = l - a;
  // Fixed-end moments (hogging): −P a b²/ℓ² at the left, −P a² b/ℓ² at the right.
  CHECK(clamped_point_load_moment(p, a, 0.0, l) == Approx(-p * a * b * b / (l * l)));
  CHECK(clamped_point_load_moment(p, a, l, l) == Approx(-p * a * a * b / (l * l)));
  // Under the load: 2 P a² b²/ℓ³.
  CHECK(clamped_point_load_moment(p, a, a, l) == Approx(2 * p * a * a * b * b / (l * l * l)));
  // Shear jumps by P at the load.
  CHECK(clamped_point_load_shear(p, a, a - 1e-9, l) - clamped_point_load_shear(p, a, a + 1e-9, l) ==
        Approx(p));
}

TEST_CASE("the stiffness root holds the supports: G^T G = K with springs and clamps",
          "[structure][supports]") {
  // The modal analysis of fine meshes works from G (modal_analysis.hpp): a spring missing from
  // G would give the frequencies of another bridge.
  BeamSpec spec;
  spec.span_lengths = {10, 12};
  spec.elements_per_span = 6;
  spec.supports = {{0, fixed, fixed},
                   {10, SupportCondition::spring(3e9), SupportCondition::spring(2e8)},
                   {22, SupportCondition::spring(1e9), free_}};
  const BeamStructure beam(spec);
  const SparseMatrix g = beam.stiffness_root();
  const Matrix gtg = Matrix(g).transpose() * Matrix(g);
  const Matrix k = Matrix(beam.stiffness());
  CHECK((gtg - k).norm() <= 1e-12 * k.norm());
}

TEST_CASE("the beam's bands and G φ are its sparse M, K and G times φ to the bit",
          "[structure][supports]") {
  // BeamStructure holds M and K as bands only and forms G φ element by element (issue 15's
  // memory); the sparse forms assembled on demand must hold the same numbers, so that the band
  // and the sparse paths (and outputs computed before the change) agree exactly.
  BeamSpec spec;
  spec.span_lengths = {10, 12};
  spec.elements_per_span = 7;
  spec.damage.push_back({3.0, 8.5, 0.6});
  spec.supports = {{0, fixed, fixed},
                   {10, SupportCondition::spring(3e9), SupportCondition::spring(2e8)},
                   {22, SupportCondition::spring(1e9), free_}};
  const BeamStructure beam(spec);
  const SparseMatrix k = beam.stiffness(), m = beam.mass();
  REQUIRE(beam.stiffness_band().n() == beam.n_dofs());
  REQUIRE(beam.stiffness_band().b() == half_bandwidth(k));
  const Band k_band = to_band(k, beam.stiffness_band().b()), m_band = to_band(m, 3);
  for (Index j = 0; j < beam.n_dofs(); ++j)
    for (Index d = 0; d <= std::min<Index>(3, j); ++d) {
      CHECK(beam.stiffness_band().at(d, j) == k_band.at(d, j));
      CHECK(beam.mass_band().at(d, j) == m_band.at(d, j));
    }
  const Vector phi = Vector::Random(beam.n_dofs());
  const Vector expected = beam.stiffness_root() * phi, got = beam.stiffness_root_product(phi);
  REQUIRE(got.size() == expected.size());
  for (Index i = 0; i < got.size(); ++i) CHECK(got[i] == expected[i]);
}
