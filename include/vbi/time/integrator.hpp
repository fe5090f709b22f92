#pragma once
/// \file
/// The state of a second-order system and the interface every time integrator implements.

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "vbi/time/second_order_system.hpp"

namespace vbi {

struct State {
  double t = 0.0;  ///< [s]
  long step = 0;   ///< number of steps taken
  Vector u;        ///< displacements [m, rad]
  Vector v;        ///< velocities [m/s, rad/s]
  Vector a;        ///< accelerations [m/s^2, rad/s^2]
};

/// Named counters an integrator reports (steps, residual evaluations, factorisations, ...).
struct IntegratorStatistic {
  std::string name;
  long value;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Makes `state.a` consistent with u, v at state.t (M a = f − C v − K u), then resume().
  void initialize(SecondOrderSystem& system, State& state);
  /// Sizes the work space for `system` and takes state.a as consistent: for a state handed over
  /// from a system of which `system` is an extension (the vehicle alone on the approach road, then
  /// the vehicle on the bridge), so that no mass factorisation is needed.
  virtual void resume(SecondOrderSystem& system, State& state) = 0;
  /// Advances `state` from t to t + dt. Throws NumericalError on failure, and when a value of
  /// the new state is not finite (each integrator checks in its own passes where it can, so the
  /// time loop needs no pass of its own).
  virtual void step(SecondOrderSystem& system, double dt, State& state) = 0;
  virtual std::string name() const = 0;
  virtual std::vector<IntegratorStatistic> statistics() const { return {}; }
};

/// Throws NumericalError("the state is no longer finite") unless every value of u, v and a is
/// finite: one pass (a NaN or an infinity anywhere makes the sum non-finite). For an integrator's
/// step() that has no pass of its own to check in; the time loop names the integrator, the step
/// and the time.
void check_finite(const State& state);

/// Whether values are finite, collected without a branch in a pass that computes them (so the
/// check costs no pass of its own): a NaN or an infinity has every exponent bit set, so adding one
/// to its exponent field carries into the sign bit, for it alone. One AND, ADD and OR a value on
/// 64-bit integers, which the compiler vectorises with the pass's arithmetic.
class FiniteCheck {
 public:
  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    carries_ |= (bits & exponent_bits) + exponent_one;
  }
  bool all_finite() const { return (carries_ >> 63) == 0; }
  /// check_finite()'s error unless every value added was finite.
  void require_finite() const;

 private:
  static constexpr std::uint64_t exponent_bits = 0x7ff0000000000000;
  static constexpr std::uint64_t exponent_one = std::uint64_t{1} << 52;
  std::uint64_t carries_ = 0;
};

/// Solves M a = f(t) − C v − K u for a (skips the solve when the right-hand side is exactly
/// zero, as for a system at rest under no load, so no mass factorisation is made then).
void consistent_acceleration(SecondOrderSystem& system, State& state, Vector& work);

}  // namespace vbi
