#pragma once
/// \file
/// A constant force P moving at constant speed over the bridge (no vehicle dynamics):
///   M ü + C u̇ + K u = −P N(x(t)),  x(t) = x0 + v0 t + a t²/2  (upward-positive DOFs, force
///   downward; constant acceleration a, or a speed profile v(x),
///   vehicle_motion.hpp).
/// The reference case of Frýba (1972), ch. 1; docs/theory.md §3.1.

#include "vbi/coupling/bridge_operator.hpp"
#include "vbi/coupling/crossing_system.hpp"
#include "vbi/coupling/deck_response.hpp"
#include "vbi/vehicle/vehicle_motion.hpp"

namespace vbi {

struct MovingForce {
  double force = 1e5;         ///< P [N], downward positive (`vehicle.force`)
  double speed = 20;          ///< v0 [m/s] at t = 0 (`vehicle.speed`)
  double start = 0;           ///< x0: position at t = 0 [m] (`vehicle.start`)
  double acceleration = 0;    ///< a [m/s^2] (`vehicle.acceleration`)
  std::shared_ptr<const SpeedProfile> profile = nullptr;  ///< v(x) (`vehicle.speed_profile`), or none
  VehicleMotion motion() const { return {speed, start, acceleration, profile}; }
  double position(double t) const {  ///< [m]
    return profile ? profile->position(start, t) : VehicleMotion{speed, start, acceleration, nullptr}.position(t);
  }
};

class MovingForceSystem final : public CrossingSystem {
 public:
  /// `sensors`: the deck sensors recorded beside the fixed columns (copied, not kept).
  MovingForceSystem(const Bridge& bridge, const MovingForce& load,
                    const SensorLayout& sensors = SensorLayout{});

  Index n_dofs() const override { return bridge_op_.n_dofs(); }
  void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                VectorRef r) override;
  void apply(const EffectiveCoefficients& c, double t, ConstVectorRef x, VectorRef y) override;
  void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override;

  const MovingForce& load() const { return load_; }
  const Bridge& bridge() const { return bridge_; }
  SystemCounters counters() const override { return {bridge_op_.n_factorizations(), 0}; }
  /// bridge_probes(): t, x_front, bridge_mid_disp, bridge_mid_acc, bridge_quarter_disp/acc, then
  /// the sensor_probes() of the layout (one load: deck_under1_*).
  const std::vector<Probe>& probes() const override { return probes_; }
  void output_row(const State& state, double* row) const override;
  double exit_time() const override;
  double highest_circular_frequency() const override;
  const Vector& displacement_bounds() const override { return bounds_; }
  std::string describe_dof(Index i) const override;

 private:
  const Bridge& bridge_;
  MovingForce load_;
  BridgeOperator bridge_op_;
  std::vector<Probe> probes_;
  mutable DeckResponse deck_;  ///< sensor columns needing the load's position or the static state
  Vector bounds_;
};

}  // namespace vbi
