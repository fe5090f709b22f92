// The integrator registry: one entry per alternative of IntegratorOptions, and the traits the
// crossing code relies on instead of the integrator's name.
#include "vbi/time/integrator_registry.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace vbi;

TEST_CASE("integrator registry: one entry per alternative, names round-trip", "[time]") {
  const auto& entries = integrator_registry();
  REQUIRE(entries.size() == std::variant_size_v<IntegratorOptions>);
  std::set<std::string> names;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    CHECK(entries[i].defaults.index() == i);  // entry i holds alternative i
    CHECK(integrator_name(entries[i].defaults) == entries[i].name);
    CHECK(make_integrator(entries[i].defaults)->name() == entries[i].name);
    names.insert(entries[i].name);
  }
  CHECK(names == std::set<std::string>{"wilson", "newmark", "ida", "generalized_alpha", "hht",
                                       "bathe", "central_difference"});
}

TEST_CASE("integrator traits: resume, evaluation lead, stability limit", "[time]") {
  const IntegratorTraits wilson = integrator_traits(WilsonOptions{1.5});
  CHECK(wilson.can_resume);
  CHECK(wilson.evaluation_lead == 1.5);  // equilibrium at t + θΔt
  CHECK(wilson.unconditionally_stable);
  CHECK(std::isinf(max_stable_step(WilsonOptions{}, 1e4)));

  CHECK(integrator_traits(NewmarkOptions{}).unconditionally_stable);
  CHECK(integrator_traits(NewmarkOptions{}).evaluation_lead == 1.0);
  // Linear acceleration (β = 1/6, γ = 1/2): ω Δt <= 1/sqrt(γ/2 − β) = sqrt(12).
  const NewmarkOptions linear{1.0 / 6.0, 0.5};
  CHECK_FALSE(integrator_traits(linear).unconditionally_stable);
  CHECK(max_stable_step(linear, 100.0) == Approx(std::sqrt(12.0) / 100.0).epsilon(1e-14));

  CHECK_FALSE(integrator_traits(IdaOptions{}).can_resume);  // its BDF history would be lost

  // The α-family evaluates at t_n + (1 − α_f)Δt, one affine step; Bathe twice (not affine); all
  // four resume (their state is u, v, a alone).
  const IntegratorTraits alpha = integrator_traits(GeneralizedAlphaOptions{0.8});
  CHECK(alpha.evaluation_lead == Approx(1.0 - 0.8 / 1.8).epsilon(1e-15));
  CHECK(alpha.affine_step);
  CHECK(alpha.can_resume);
  CHECK(alpha.unconditionally_stable);
  CHECK(integrator_traits(HhtOptions{-0.1}).evaluation_lead == Approx(0.9).epsilon(1e-15));
  const IntegratorTraits bathe = integrator_traits(BatheOptions{});
  CHECK(bathe.evaluation_lead == 1.0);
  CHECK_FALSE(bathe.affine_step);
  CHECK(bathe.can_resume);
  CHECK(std::isinf(max_stable_step(BatheOptions{}, 1e6)));
  const IntegratorTraits central = integrator_traits(CentralDifferenceOptions{});
  CHECK_FALSE(central.unconditionally_stable);
  CHECK(central.affine_step);
  CHECK(max_stable_step(CentralDifferenceOptions{}, 1e4) == 2e-4);
  CHECK(stability_condition(CentralDifferenceOptions{}) ==
        "is explicit: stable only for omega_max dt <= 2");
  CHECK(stability_condition(WilsonOptions{}).empty());
}
