// The integrators' own finiteness check (vbi/time/integrator.hpp: check_finite, FiniteCheck): a
// step that leaves a value of the state not finite throws, and the time loop names the integrator,
// the step and the time, for Newmark-β, Wilson-θ and IDA alike (the loop itself does not look).
#include "vbi/time/integrator.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <memory>
#include <string>

#include "../support/dense_system.hpp"
#include "vbi/core/error.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/time/time_loop.hpp"

using namespace vbi;

namespace {

class Nothing final : public Observer {
 public:
  void observe(const State&) override {}
};

}  // namespace

TEST_CASE("check_finite: a NaN or an infinity in u, v or a throws, a finite state does not",
          "[time]") {
  State s;
  s.u = Vector::Constant(3, 1e300);  // finite, however large
  s.v = Vector::Zero(3);
  s.a = Vector::Zero(3);
  CHECK_NOTHROW(check_finite(s));
  for (Vector* part : {&s.u, &s.v, &s.a}) {
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
      const double kept = (*part)[1];
      (*part)[1] = bad;
      CHECK_THROWS_WITH(check_finite(s), "the state is no longer finite");
      (*part)[1] = kept;
    }
  }
}

TEST_CASE("FiniteCheck: finite however large or small, not for a NaN or an infinity", "[time]") {
  using limits = std::numeric_limits<double>;
  FiniteCheck finite;
  for (const double x : {0.0, -0.0, 1.0, -limits::max(), limits::max(), limits::min(),
                         limits::denorm_min(), -limits::denorm_min(), 1e308 * 1.7})
    finite.add(x);
  CHECK(finite.all_finite());
  CHECK_NOTHROW(finite.require_finite());
  for (const double bad : {limits::infinity(), -limits::infinity(), limits::quiet_NaN(),
                           -limits::quiet_NaN(), limits::signaling_NaN()}) {
    FiniteCheck check = finite;
    check.add(bad);
    check.add(1.0);  // a finite value after it does not hide it
    CHECK_FALSE(check.all_finite());
    CHECK_THROWS_WITH(check.require_finite(), "the state is no longer finite");
  }
}

TEST_CASE("every integrator stops a state that is no longer finite at the step it happens",
          "[time]") {
  for (const IntegratorEntry& entry : integrator_registry()) {
    INFO(entry.name);
    // A force that becomes infinite at t = 0.0055 s: the step to t = 0.006 s is the first whose
    // evaluations see it (Wilson-θ's at t + θΔt, Newmark's and IDA's at t + Δt or before).
    test::DenseSystem forced(Matrix::Identity(1, 1), Matrix::Zero(1, 1),
                             Matrix::Constant(1, 1, 4 * M_PI * M_PI), [](double t) {
                               return Vector::Constant(
                                   1, t < 0.0055 ? 0.0 : std::numeric_limits<double>::infinity());
                             });
    const std::unique_ptr<Integrator> integrator = make_integrator(entry.defaults);
    State s;
    s.u = Vector::Constant(1, 1.0);
    s.v = Vector::Zero(1);
    Nothing nothing;
    integrate(forced, *integrator, s, 1e-3, 5, nothing);  // to t = 0.005 s: finite
    try {
      integrate_steps(forced, *integrator, s, 1e-3, 5, nothing);
      FAIL("no error");
    } catch (const NumericalError& e) {
      CHECK(e.step() == 6);
      CHECK_THAT(e.what(), Catch::StartsWith(entry.name + ": "));
    }
  }
}
