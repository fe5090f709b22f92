#pragma once
/// \file
/// Constant forces P_k moving over the bridge (no vehicle dynamics):
///   M ü + C u̇ + K u = −Σ_k P_k N(x_k(t)),  x_k(t) = x0 + s (v0 τ + a τ²/2)  (upward-positive
///   DOFs, forces downward; each with its own start, start time, speed, constant acceleration and
///   direction s, or a speed profile v(x), vehicle_motion.hpp). One force is Frýba's case.
/// The reference case of Frýba (1972), ch. 1; docs/theory.md §3.1.

#include "vbi/coupling/bridge_solver.hpp"
#include "vbi/coupling/crossing_system.hpp"
#include "vbi/vehicle/vehicle_motion.hpp"

namespace vbi {

struct MovingForce {
  double force = 1e5;         ///< P [N], downward positive (`vehicle.force`)
  double speed = 20;          ///< v0 [m/s] at t = 0 (`vehicle.speed`)
  double start = 0;           ///< x0: position at t = 0 [m] (`vehicle.start`)
  double acceleration = 0;    ///< a [m/s^2] (`vehicle.acceleration`)
  std::shared_ptr<const SpeedProfile> profile = nullptr;  ///< v(x) (`vehicle.speed_profile`), or none
  Direction direction = Direction::forward;  ///< (`traffic.directions`)
  double start_time = 0.0;                   ///< [s] (`traffic.start_times`)
  VehicleMotion motion() const {
    return {speed, start, acceleration, profile, direction, start_time};
  }
  double position(double t) const {  ///< [m]
    return profile ? profile->position(start, t)
                   : VehicleMotion{speed, start, acceleration, nullptr, direction, start_time}
                         .position(t);
  }
};

class MovingForceSystem final : public CrossingSystem {
 public:
  /// What a crossing records is a recorder's (recording/moving_force_recorder.hpp): it reads the
  /// system through bridge(), motions() and forces().
  MovingForceSystem(const Bridge& bridge, const MovingForce& load);
  /// Several forces at once (at least one; the first is the one of x_front).
  MovingForceSystem(const Bridge& bridge, const std::vector<MovingForce>& loads);

  Index n_dofs() const override { return bridge_solver_->n_dofs(); }
  void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                VectorRef r) override;
  void apply(const EffectiveCoefficients& c, double t, ConstVectorRef x, VectorRef y) override;
  void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override;
  /// Two: the bridge's solver keeps two factorisations.
  void keep_coefficient_sets(int count) override {
    if (count >= 2) bridge_solver_->keep_factorizations(2);
  }

  const MovingForce& load() const { return loads_.front(); }
  const std::vector<MovingForce>& loads() const { return loads_; }
  const Bridge& bridge() const { return bridge_; }
  SystemCounters counters() const override { return {bridge_solver_->n_factorizations(), 0}; }
  const std::vector<VehicleMotion>& motions() const { return motions_; }  ///< of each force
  const std::vector<double>& forces() const { return forces_; }           ///< P_k [N]
  /// When the last force leaves the bridge [s].
  double exit_time() const override;
  double highest_circular_frequency() const override;
  const Vector& displacement_bounds() const override { return bounds_; }
  std::string describe_dof(Index i) const override;

 private:
  const Bridge& bridge_;
  std::vector<MovingForce> loads_;
  std::vector<VehicleMotion> motions_;  ///< of each force
  std::vector<double> forces_;          ///< P_k [N]
  std::unique_ptr<BridgeSolver> bridge_solver_;
  Vector bounds_;
};

}  // namespace vbi
