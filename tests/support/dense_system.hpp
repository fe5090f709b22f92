#pragma once
// A small dense linear system M ü + C u̇ + K u = f(t) for integrator tests (test support only).
#include <Eigen/Dense>
#include <functional>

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
  return DenseSystem(Matrix::Identity(1, 1), Matrix::Zero(1, 1), Matrix::Constant(1, 1, omega * omega));
}

}  // namespace vbi::test
