// Bathe's composite scheme (vbi/time/bathe.hpp): its order on the oscillator of docs/theory.md
// §4.4, the two effective matrices kept by the system, resume to the bit. (Spectral radius,
// period elongation and amplitude decay against the closed form: validation/sdof_dispersion.)
#include "vbi/time/bathe.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <vector>

#include "../support/integrator_checks.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

namespace {

/// The two-DOF system, recording the coefficient sets solved with and what it was asked to keep.
class RecordingSystem final : public test::DenseSystem {
 public:
  RecordingSystem() : DenseSystem(test::forced_two_dof()) {}
  void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override {
    sets.push_back(c);
    times.push_back(t);
    DenseSystem::solve(c, t, b, x);
  }
  void keep_coefficient_sets(int count) override { kept = count; }
  std::vector<EffectiveCoefficients> sets;
  std::vector<double> times;
  int kept = 1;
};

}  // namespace

TEST_CASE("Bathe: gamma outside (0, 1) is a clear error", "[time]") {
  CHECK_THROWS_AS(BatheComposite(0.0), PreconditionError);
  CHECK_THROWS_AS(BatheComposite(1.0), PreconditionError);
  CHECK_NOTHROW(BatheComposite(0.3));
}

TEST_CASE("Bathe: second order in dt for gamma = 1/2 and 2 - sqrt(2)", "[time]") {
  for (const double gamma : {0.5, 2.0 - std::sqrt(2.0), 0.2}) {
    BatheComposite integrator(gamma);
    INFO("gamma " << gamma);
    CHECK(test::observed_order(integrator) > 1.95);
    CHECK(test::observed_order(integrator) < 2.05);
  }
}

TEST_CASE("Bathe: two sub-steps a step, their two matrices asked to be kept", "[time]") {
  RecordingSystem system;
  BatheComposite bathe;
  State s;
  s.u = Vector::Constant(2, 0.01);
  s.v = Vector::Zero(2);
  bathe.initialize(system, s);
  CHECK(system.kept == 2);
  system.sets.clear();
  system.times.clear();
  for (int i = 0; i < 10; ++i) bathe.step(system, 0.01, s);
  REQUIRE(system.sets.size() == 20);
  // γ = 1/2: M + Δt/4 C + Δt²/16 K at t_n + Δt/2, then M + Δt/3 C + Δt²/9 K at t_{n+1}.
  CHECK(system.sets[0] == bathe.first_coefficients(0.01));
  CHECK(system.sets[1] == bathe.second_coefficients(0.01));
  CHECK(system.sets[0].damping == Approx(0.01 / 4).epsilon(1e-15));
  CHECK(system.sets[1].damping == Approx(0.01 / 3).epsilon(1e-15));
  CHECK(system.times[0] == Approx(0.005).epsilon(1e-14));
  CHECK(system.times[1] == Approx(0.01).epsilon(1e-14));
  std::set<std::vector<double>> distinct;
  for (const EffectiveCoefficients& c : system.sets)
    distinct.insert({c.mass, c.damping, c.stiffness});
  CHECK(distinct.size() == 2);
  // γ = 2 − √2: the two matrices coincide (to rounding).
  const BatheComposite equal(2.0 - std::sqrt(2.0));
  CHECK(equal.first_coefficients(0.01).damping ==
        Approx(equal.second_coefficients(0.01).damping).epsilon(1e-14));
}

TEST_CASE("Bathe: a resumed integrator continues to the bit", "[time]") {
  CHECK(test::resumes_bit_identically([] { return std::make_unique<BatheComposite>(0.5); }, 2e-3,
                                      200, 99));
}
