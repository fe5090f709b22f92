#pragma once
// A small dense linear system M ü + C u̇ + K u = f(t) for integrator tests (test support only).
#include <Eigen/Dense>
#include <cmath>
#include <functional>

#include "vbi/time/integrator.hpp"
#include "vbi/time/second_order_system.hpp"

namespace vbi::test {

class DenseSystem : public SecondOrderSystem {
 public:
  DenseSystem(Matrix m, Matrix c, Matrix k, std::function<Vector(double)> f = {})
      : m_(std::move(m)), c_(std::move(c)), k_(std::move(k)), f_(std::move(f)) {}
  Index n_dofs() const override { return m_.rows(); }
  void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                VectorRef r) override {
    r = -(m_ * a + c_ * v + k_ * u);
    if (f_) r += f_(t);
  }
  void apply(const EffectiveCoefficients& c, double, ConstVectorRef x, VectorRef y) override {
    y = (c.mass * m_ + c.damping * c_ + c.stiffness * k_) * x;
  }
  void solve(const EffectiveCoefficients& c, double, ConstVectorRef b, VectorRef x) override {
    x = (c.mass * m_ + c.damping * c_ + c.stiffness * k_).lu().solve(b);
  }

 private:
  Matrix m_, c_, k_;
  std::function<Vector(double)> f_;
};

/// Undamped SDOF u'' + ω² u = 0.
inline DenseSystem oscillator(double omega) {
  return DenseSystem(Matrix::Identity(1, 1), Matrix::Zero(1, 1),
                     Matrix::Constant(1, 1, omega * omega));
}

/// Error of u at t = 1.125 s for u'' + (2π)² u = 0, u(0) = 1, u'(0) = 0, in n_steps steps
/// (docs/theory.md §4.4's convergence test: not at whole periods, where the phase error hides).
inline double oscillator_error(Integrator& integrator, int n_steps) {
  DenseSystem sdof = oscillator(2 * M_PI);
  State s;
  s.u = Vector::Constant(1, 1.0);
  s.v = Vector::Zero(1);
  integrator.initialize(sdof, s);
  const double dt = 1.125 / n_steps;
  for (int i = 0; i < n_steps; ++i) integrator.step(sdof, dt, s);
  return std::abs(s.u[0] - std::cos(2 * M_PI * 1.125));
}

}  // namespace vbi::test
