#pragma once
// Checks every fixed-step integrator's tests share (test support only): the observed order on
// docs/theory.md §4.4's oscillator, and that a fresh integrator resumed from a state continues
// with the bits of the one that took it there.
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

#include "dense_system.hpp"
#include "vbi/time/integrator.hpp"

namespace vbi::test {

/// The observed order of u's error at t = 1.125 s between 100 and 800 steps (three halvings).
inline double observed_order(Integrator& integrator) {
  return std::log2(oscillator_error(integrator, 100) / oscillator_error(integrator, 800)) / 3.0;
}

/// A damped, forced two-DOF system (coupled through mass, damping and stiffness).
inline DenseSystem forced_two_dof() {
  Matrix m(2, 2), c(2, 2), k(2, 2);
  m << 2.0, 0.3, 0.3, 1.0;
  c << 0.4, -0.1, -0.1, 0.2;
  k << 300.0, -120.0, -120.0, 150.0;
  return DenseSystem(m, c, k, [](double t) {
    Vector f(2);
    f << std::sin(7.0 * t), 2.0 * std::cos(3.0 * t) - 1.0;
    return f;
  });
}

inline bool same_bits(const Vector& x, const Vector& y) {
  return x.size() == y.size() &&
         std::memcmp(x.data(), y.data(), static_cast<std::size_t>(x.size()) * sizeof(double)) == 0;
}

/// Whether n_steps straight equal n_first steps, then a new integrator resumed on a copy of the
/// state for the rest, to the bit (u, v, a, t and the step count).
inline bool resumes_bit_identically(const std::function<std::unique_ptr<Integrator>()>& make,
                                    double dt, int n_steps, int n_first) {
  DenseSystem system = forced_two_dof();
  State straight;
  straight.u = Vector::Constant(2, 0.01);
  straight.v = Vector::Zero(2);
  State resumed = straight;
  const std::unique_ptr<Integrator> one = make();
  one->initialize(system, straight);
  for (int i = 0; i < n_steps; ++i) one->step(system, dt, straight);

  const std::unique_ptr<Integrator> first = make();
  first->initialize(system, resumed);
  for (int i = 0; i < n_first; ++i) first->step(system, dt, resumed);
  State handed_over = resumed;  // a copy: nothing of the first integrator goes with it
  const std::unique_ptr<Integrator> second = make();
  second->resume(system, handed_over);
  for (int i = n_first; i < n_steps; ++i) second->step(system, dt, handed_over);
  return same_bits(straight.u, handed_over.u) && same_bits(straight.v, handed_over.v) &&
         same_bits(straight.a, handed_over.a) && straight.t == handed_over.t &&
         straight.step == handed_over.step;
}

}  // namespace vbi::test
