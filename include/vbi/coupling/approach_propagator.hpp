#pragma once
/// \file
/// The approach as a fixed recurrence. While no axle is on the bridge, the vehicles alone on the
/// rigid road are a linear time-invariant system driven by the road: its residual is
/// −M a − C v − K u + Σ e_i g_i(t), g_i = k_t r_i + c_t v r'_i the road force on wheel i. For an
/// integrator whose step is affine (IntegratorTraits::affine_step: Wilson-θ, Newmark), one step of
/// that system is then
///
///   x_{n+1} = Φ x_n + Γ g(t_n + τ),   x = (u, v, a),
///
/// τ the one time past t_n at which the step evaluates the system. Φ (3n × 3n) and Γ (3n × wheels)
/// are taken from the integrator itself, by stepping it once from each unit state and each unit
/// wheel force, so the recurrence is that integrator to rounding, and a step costs one small
/// product of sizes known at compile time for the quarter and half car, instead of the
/// integrator's dynamic-size vector algebra and two virtual calls (docs/theory.md §4.6).

#include <memory>

#include "vbi/coupling/vehicle_on_road_system.hpp"
#include "vbi/time/time_loop.hpp"

namespace vbi {

class ApproachPropagator {
 public:
  /// The recurrence of `integrator` (initialised or resumed on `system`; it is left resumed on a
  /// probe of the same size) with step dt [s], or nullptr if a step did not evaluate the system
  /// exactly once at a fixed time past t_n (then the integrator must be stepped as usual).
  static std::unique_ptr<ApproachPropagator> extract(VehicleOnRoadSystem& system,
                                                     Integrator& integrator, double dt);

  /// Takes n_steps steps from `state` (u, v, a consistent; t, step advanced as the integrator
  /// does). A state is handed to `observer` when its time is >= observe_from [s], and always
  /// when a displacement exceeds `bounds` (one per vehicle DOF), so that the observer's growth
  /// check reports it. Throws NumericalError (step, time) for a state that is not finite.
  void advance(State& state, long n_steps, double observe_from, const Vector& bounds,
               Observer& observer, const std::string& integrator_name) const;

  const Matrix& transition() const { return transition_; }  ///< Φ
  const Matrix& input() const { return input_; }            ///< Γ [per N]
  double evaluation_offset() const { return offset_; }      ///< τ [s]
  double dt() const { return dt_; }                         ///< Δt [s]
  /// The vehicles and the road whose forces drive the recurrence.
  const VehicleOnRoadSystem& system() const { return system_; }

 private:
  ApproachPropagator(const VehicleOnRoadSystem& system, double dt) : system_(system), dt_(dt) {}
  template <int States, int Wheels>
  void advance_fixed(State& state, long n_steps, double observe_from, const Vector& bounds,
                     Observer& observer, const std::string& integrator_name) const;

  const VehicleOnRoadSystem& system_;
  double dt_;          ///< [s]
  double offset_ = 0;  ///< τ [s]
  Matrix transition_;  ///< Φ
  Matrix input_;       ///< Γ
};

}  // namespace vbi
