#pragma once
/// \file
/// The "integrable" of the time integrators (Chrono's ChIntegrableIIorder, MFEM's
/// SecondOrderTimeDependentOperator): a linear, possibly time-varying, second-order system
///     M ü + C(t) u̇ + K(t) u = f(t).
/// The integrator owns its coefficients (cm, cc, ck); the system owns how to solve with them
/// (OpenSees' Newmark::formEleTangent passes c1, c2, c3 the same way).

#include "vbi/linalg/sparse.hpp"

namespace vbi {

/// The weights of the effective matrix cm M + cc C + ck K.
struct EffectiveCoefficients {
  double mass = 0.0;
  double damping = 0.0;
  double stiffness = 0.0;
  bool operator==(const EffectiveCoefficients& o) const {
    return mass == o.mass && damping == o.damping && stiffness == o.stiffness;
  }
  bool operator!=(const EffectiveCoefficients& o) const { return !(*this == o); }
};

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  virtual Index n_dofs() const = 0;

  /// r = f(t) − M a − C(t) v − K(t) u. Must not allocate.
  virtual void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                        VectorRef r) = 0;

  /// y = (cm M + cc C(t) + ck K(t)) x. Must not allocate.
  virtual void apply(const EffectiveCoefficients& c, double t, ConstVectorRef x, VectorRef y) = 0;

  /// Solves (cm M + cc C(t) + ck K(t)) x = b. A system factorises its constant part once per
  /// coefficient set and keeps it; with the same coefficients it must not allocate.
  virtual void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) = 0;

  /// An integrator whose step solves with `count` coefficient sets in turn (Bathe's composite
  /// scheme: 2, one a sub-step) says so before it steps: a system that factorises then keeps that
  /// many factorisations, one a set, so that none is refactorised in the time loop. A system
  /// that keeps nothing ignores it (the default). At most 2 are kept.
  virtual void keep_coefficient_sets(int count) { (void)count; }
};

}  // namespace vbi
