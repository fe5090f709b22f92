#pragma once
/// \file
/// SUNDIALS IDA (variable-order, variable-step BDF) on the first-order residual form
///     F(t, y, ẏ) = [ u̇ − v ;  M v̇ + C v + K u − f ] = 0,   y = [u; v].
/// Its Newton systems (∂F/∂y + cj ∂F/∂ẏ) δ = b are solved by a matrix-embedded SUNLinearSolver
/// that eliminates δv = cj δu − b_u and leaves (K + cj C + cj² M) δu = b_v + (C + cj M) b_u —
/// the same effective-matrix solve as Newmark and Wilson, so the system refactorises (numerically
/// only, symbolic analysis kept) exactly when cj changes. SUNDIALS example idaAnalytic_mels.c.
/// `step(dt)` returns the state interpolated by IDA at t + dt (output interval, not IDA's step).

#include <exception>
#include <memory>

#include "vbi/time/integrator.hpp"

namespace vbi {

struct IdaOptions {
  double rtol = 1e-8;   ///< relative tolerance [-], > 0
  double atol = 1e-12;  ///< absolute tolerance [m, m/s], > 0
  int max_order = 5;    ///< maximum BDF order, 1..5
};

/// Precondition (PreconditionError): rtol, atol > 0, max_order 1..5 (the keys are checked by io/).
void validate(const IdaOptions& options);

class Ida final : public Integrator {
 public:
  explicit Ida(const IdaOptions& options = {});
  ~Ida() override;
  Ida(const Ida&) = delete;
  Ida& operator=(const Ida&) = delete;

  /// Starts IDA afresh from (u, v, a) as given (IDA's BDF history cannot be handed over).
  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  std::string name() const override { return "ida"; }
  /// IDA's counters: steps, residual evaluations, nonlinear iterations, error-test failures,
  /// linear solves, cj changes (= numeric refactorisations of the effective matrix).
  std::vector<IntegratorStatistic> statistics() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vbi
