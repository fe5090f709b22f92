// SUNDIALS IDA (vbi/time/ida.hpp): tolerance response, parameter errors, exceptions out of the
// callbacks, IDA's failures as exceptions (and not on stderr), re-initialisation.
// (Dispersion and convergence order: validation/sdof_dispersion.)
#include "vbi/time/ida.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../support/dense_system.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

namespace {

using vbi::test::oscillator_error;

/// Redirects file descriptor 2 to a file while alive; text() is what was written there.
class CaptureStderr {
 public:
  CaptureStderr() : path_("ida_test_stderr.txt") {
    std::fflush(stderr);
    saved_ = dup(2);
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(saved_ >= 0);
    REQUIRE(fd >= 0);
    dup2(fd, 2);
    close(fd);
  }
  ~CaptureStderr() { restore(); }
  CaptureStderr(const CaptureStderr&) = delete;
  CaptureStderr& operator=(const CaptureStderr&) = delete;
  std::string text() {
    restore();
    std::ifstream in(path_);
    std::stringstream s;
    s << in.rdbuf();
    in.close();
    std::remove(path_.c_str());
    return s.str();
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    saved_ = -1;
  }
  std::string path_;
  int saved_ = -1;
};

State at_rest_displaced() {
  State s;
  s.u = Vector::Constant(1, 1.0);
  s.v = Vector::Zero(1);
  return s;
}

}  // namespace

TEST_CASE("IDA: error falls as rtol falls", "[time]") {
  double previous = 1.0;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    Ida ida(IdaOptions{rtol, rtol * 1e-4, 5});
    const double error = oscillator_error(ida, 100);
    CHECK(error < previous / 5);
    previous = error;
  }
  CHECK(previous < 1e-6);
}

TEST_CASE("IDA: tolerances out of range are clear errors", "[time]") {
  CHECK_THROWS_AS(Ida(IdaOptions{0.0, 1e-12, 5}), PreconditionError);
  CHECK_THROWS_AS(Ida(IdaOptions{1e-8, -1.0, 5}), PreconditionError);
}

TEST_CASE("an exception inside an IDA callback is carried out, not swallowed", "[time]") {
  struct Throwing : test::DenseSystem {
    Throwing() : DenseSystem(Matrix::Identity(1, 1), Matrix::Zero(1, 1), Matrix::Identity(1, 1)) {}
    void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                  VectorRef r) override {
      if (t > 0.5) throw std::domain_error("boom at t > 0.5");
      DenseSystem::residual(t, u, v, a, r);
    }
  } system;
  Ida ida;
  State s;
  s.u = Vector::Constant(1, 1.0);
  s.v = Vector::Zero(1);
  ida.initialize(system, s);
  CHECK_THROWS_WITH(([&] {
                      for (int i = 0; i < 10; ++i) ida.step(system, 0.1, s);
                    })(),
                    "boom at t > 0.5");
}

TEST_CASE("an exception inside IDA's linear solve stops IDA at once and is carried out", "[time]") {
  // The solve callback reports a caught exception as an unrecoverable linear-solver failure
  // (SUNLS_PACKAGE_FAIL_UNREC / SUN_ERR_EXT_FAIL): IDA must give up on the first one. A
  // recoverable code would make IDA retry with smaller steps, calling solve() again.
  struct ThrowingSolve : test::DenseSystem {
    ThrowingSolve()
        : DenseSystem(Matrix::Identity(1, 1), Matrix::Zero(1, 1), Matrix::Identity(1, 1)) {}
    void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override {
      if (t > 0.5) {
        ++throwing_calls;
        throw std::domain_error("solve: boom at t > 0.5");
      }
      DenseSystem::solve(c, t, b, x);
    }
    int throwing_calls = 0;
  } system;
  Ida ida;
  State s = at_rest_displaced();
  ida.initialize(system, s);
  CHECK_THROWS_WITH(([&] {
                      for (int i = 0; i < 10; ++i) ida.step(system, 0.1, s);
                    })(),
                    "solve: boom at t > 0.5");
  CHECK(system.throwing_calls == 1);
}

TEST_CASE("IDA's own failures are NumericalErrors naming IDA's flag, and silent on stderr",
          "[time]") {
  // A residual that is not finite past t = 0: IDA cuts its first step until it gives up.
  struct NotFinite : test::DenseSystem {
    NotFinite() : DenseSystem(Matrix::Identity(1, 1), Matrix::Zero(1, 1), Matrix::Identity(1, 1)) {}
    void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                  VectorRef r) override {
      DenseSystem::residual(t, u, v, a, r);
      if (t > 0.0) r[0] = std::numeric_limits<double>::quiet_NaN();
    }
  } system;
  Ida ida;
  State s = at_rest_displaced();
  ida.initialize(system, s);
  std::string message;
  CaptureStderr captured;
  try {
    for (int i = 0; i < 10; ++i) ida.step(system, 0.1, s);
  } catch (const NumericalError& e) {
    message = e.what();
  }
  const std::string printed = captured.text();
  CHECK_THAT(message, Catch::StartsWith("IDA: IDASolve failed: IDA_"));
  CHECK(printed.empty());
  CHECK(s.t == 0.0);  // no step was taken
}

TEST_CASE("IDA: initialize() again starts afresh, as a new integrator would", "[time]") {
  test::DenseSystem sdof = test::oscillator(2 * M_PI);
  const auto run = [&](Ida& ida) {
    State s = at_rest_displaced();
    ida.initialize(sdof, s);
    for (int i = 0; i < 40; ++i) ida.step(sdof, 0.025, s);
    return s;
  };
  Ida reused;
  run(reused);
  const long first_steps = reused.statistics()[0].value;
  const State again = run(reused);
  Ida fresh;
  const State once = run(fresh);
  REQUIRE(reused.statistics()[0].name == "ida_steps");
  CHECK(first_steps > 0);
  CHECK(reused.statistics()[0].value == fresh.statistics()[0].value);
  CHECK(again.t == once.t);
  CHECK(again.u[0] == once.u[0]);  // the same arithmetic: bit for bit
  CHECK(again.v[0] == once.v[0]);
  CHECK(again.a[0] == once.a[0]);
}

TEST_CASE("IDA: step() before initialize() is a logic error", "[time]") {
  test::DenseSystem sdof = test::oscillator(1.0);
  State s = at_rest_displaced();
  s.a = Vector::Zero(1);
  Ida ida;
  CHECK_THROWS_AS(ida.step(sdof, 0.1, s), std::logic_error);
  for (const IntegratorStatistic& statistic : ida.statistics()) CHECK(statistic.value == 0);
}
