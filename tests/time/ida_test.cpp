// SUNDIALS IDA (vbi/time/ida.hpp): tolerance response, parameter errors, exceptions out of
// callbacks. (Dispersion and convergence order: validation/sdof_dispersion.)
#include "vbi/time/ida.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../support/dense_system.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

namespace {

using vbi::test::oscillator_error;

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
  CHECK_THROWS_WITH(Ida(IdaOptions{0.0, 1e-12, 5}), Catch::StartsWith("solver.rtol"));
  CHECK_THROWS_WITH(Ida(IdaOptions{1e-8, -1.0, 5}), Catch::StartsWith("solver.atol"));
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
