// Assembled seed bridge: frequencies (docs/theory.md §2.2), static deflection, continuous spans,
// damage, location vector.
#include "vbi/structure/beam_structure.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/structure/modal_analysis.hpp"

using namespace vbi;

namespace {
double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST_CASE("seed bridge: 20-element frequencies and exact frequencies", "[structure]") {
  const BeamStructure beam(BeamSpec{});
  REQUIRE(beam.n_dofs() == 40);
  const std::vector<double> f = lowest_frequencies_hz(beam.stiffness(), beam.mass(), 6);
  // docs/theory.md §2.2, 20-element consistent-mass values (5 significant digits given there).
  const double fe[] = {5.65528, 22.6213, 50.8992, 90.4941, 141.4187, 203.6988};
  for (int i = 0; i < 6; ++i) CHECK(relative(f[i], fe[i]) < 1e-5);
  // Exact: f_n = n^2 pi/(2 L^2) sqrt(EJ/mu).
  const double c = std::sqrt(3.5e10 * 0.5273 / 28125.0);
  for (int n = 1; n <= 3; ++n)
    CHECK(relative(f[n - 1], n * n * M_PI / (2 * 15.0 * 15.0) * c) < 1e-3);
}

TEST_CASE("static unit load at midspan gives L^3/(48 EJ)", "[structure]") {
  const BeamStructure beam(BeamSpec{});
  const BeamLocation mid = beam.locate(7.5);
  Vector f = Vector::Zero(beam.n_dofs());
  mid.scatter(1.0, f);
  CholmodFactor factor;
  factor.factorize(beam.stiffness());
  Vector u;
  factor.solve(f, u);
  const double exact = std::pow(15.0, 3) / (48 * 3.5e10 * 0.5273);
  CHECK(exact == Approx(3.809840e-9).epsilon(1e-6));
  CHECK(relative(mid.interpolate(u), exact) < 1e-10);
}

TEST_CASE("two equal continuous spans: f1 equals the single-span f1", "[structure]") {
  const BeamStructure single(BeamSpec{});
  BeamSpec two;
  two.span_lengths = {15.0, 15.0};
  const BeamStructure continuous(two);
  const double f1 = lowest_frequencies_hz(single.stiffness(), single.mass(), 1)[0];
  const double f1_two = lowest_frequencies_hz(continuous.stiffness(), continuous.mass(), 1)[0];
  CHECK(relative(f1_two, f1) < 1e-6);
  // Unequal spans exercise the binary-search location.
  BeamSpec unequal;
  unequal.span_lengths = {10.0, 15.0};
  const BeamStructure b(unequal);
  CHECK(b.locate(12.0).element == 20 + static_cast<int>(2.0 / 0.75));
  CHECK(b.free_dof(20, 0) == -1);  // the intermediate support
}

TEST_CASE("damage lowers f1 by what a converged fine mesh gives", "[structure]") {
  // Half the stiffness over 6 m .. 9 m (element boundaries of every mesh below).
  const auto f1_with = [](int elements, bool damaged) {
    BeamSpec spec;
    spec.elements_per_span = elements;
    if (damaged) spec.damage.push_back({6.0, 9.0, 0.5});
    const BeamStructure beam(spec);
    return lowest_frequencies_hz(beam.stiffness(), beam.mass(), 1)[0];
  };
  const double drop_20 = 1 - f1_with(20, true) / f1_with(20, false);
  const double drop_fine = 1 - f1_with(320, true) / f1_with(320, false);
  CHECK(drop_fine > 0.05);                                       // a real effect, not round-off
  CHECK(std::abs(drop_20 - drop_fine) < 1e-4 * drop_fine * 10);  // 20 elements: within 0.1 %
}

TEST_CASE("location vector: zero off the bridge, interpolating on it", "[structure]") {
  const BeamStructure beam(BeamSpec{});
  CHECK_FALSE(beam.locate(-0.1).on_beam);
  CHECK_FALSE(beam.locate(15.01).on_beam);
  const BeamLocation end = beam.locate(15.0);
  CHECK(end.on_beam);
  CHECK(end.element == 19);
  const BeamLocation loc = beam.locate(3.3);
  CHECK(loc.element == 4);
  CHECK(loc.shape[0] + loc.shape[2] == Approx(1.0));
}

// Single values (spans > 0, elements >= 1, factors > 0) are checked where the keys are read
// (tests/io/config_test.cpp); validate() holds the invariants between fields, reported as the
// user sees them (SpecError named by its key).
TEST_CASE("bad bridge input is a clear error naming the key", "[structure]") {
  const auto message = [](BeamSpec spec) {
    try {
      validate(spec);
    } catch (const SpecError& e) {
      return std::string(with_key(e).what());
    }
    return std::string("no error");
  };
  BeamSpec s;
  s.span_lengths = {};
  CHECK_THAT(message(s), Catch::StartsWith("bridge.spans"));
  s = BeamSpec{};
  s.damage = {{9, 6, 0.5}};
  CHECK_THAT(message(s), Catch::StartsWith("bridge.damage") && Catch::Contains("x0 < x1"));
  s.damage = {{10, 16, 0.5}};
  CHECK_THAT(message(s), Catch::StartsWith("bridge.damage") && Catch::Contains("on the deck"));
}
