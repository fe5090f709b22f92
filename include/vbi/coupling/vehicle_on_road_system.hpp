#pragma once
/// \file
/// The vehicle alone on a rigid road: the coupled system's vehicle rows while no axle is on the
/// bridge and the bridge is at rest (then the bridge rows are identically zero). Integrating it
/// instead of the coupled system makes a long approach road cost a few vehicle DOFs per step.
/// Several vehicles (traffic.hpp) are integrated together, uncoupled (block-diagonal matrices).

#include "vbi/coupling/vehicle_bridge_system.hpp"

namespace vbi {

class VehicleOnRoadSystem final : public SecondOrderSystem {
 public:
  /// Vehicles up to this many DOFs (fixed-capacity storage); a larger one integrates its approach
  /// in the coupled system, whose vehicle-only solve does the same work.
  static constexpr Index max_dofs = 24;
  VehicleOnRoadSystem(const Vehicle& vehicle, const RoadProfile& road, const VehicleMotion& motion);
  /// Every vehicle of `traffic` (copied; its vehicles must outlive the system), at most max_dofs
  /// DOFs in all.
  VehicleOnRoadSystem(const Traffic& traffic, const RoadProfile& road);

  Index n_dofs() const override { return traffic_.n_dofs(); }
  /// r = −M a − C_s v − K_s q − Σ e_i F_i,  F_i = k_t (y_ui − r_i) + c_t (ẏ_ui − v r'_i).
  void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                VectorRef r) override;
  void apply(const EffectiveCoefficients& c, double t, ConstVectorRef x, VectorRef y) override;
  /// The road's force on each wheel at t, g_i = k_t r_i + c_t v r'_i [N] (wheel order of the
  /// traffic): the residual is −M a − C v − K u + Σ e_i g_i, C and K with the tyres.
  void road_forces(double t, double* g) const;
  const Traffic& traffic() const { return traffic_; }
  const RoadProfile& road() const { return road_; }
  /// Dense LU of cm M + cc C + ck K, kept between calls with the same coefficients (and, where
  /// two sets are kept, with the set before).
  void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override;
  void keep_coefficient_sets(int count) override { keeps_two_ = keeps_two_ || count >= 2; }

 private:
  /// f(wheel index, wheel, road elevation r [m], convective rate v r' [m/s]) for each wheel at t.
  template <class WheelFunction>
  void for_each_wheel(double t, WheelFunction&& f) const;
  // Fixed-capacity types: the products of these few-DOF matrices are inlined loops, not BLAS-like
  // kernel calls, which matters at ~10^4 steps per crossing.
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_dofs, max_dofs>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_dofs, 1>;
  Traffic traffic_;
  const RoadProfile& road_;
  SmallMatrix mass_, damping_, stiffness_, suspension_damping_, suspension_stiffness_;
  /// (cm M + cc C + ck K)⁻¹ for factorized_for_ (a few DOFs, well conditioned): the last, and
  /// where two sets are kept the one before.
  EffectiveCoefficients factorized_for_[2] = {{-1, -1, -1}, {-1, -1, -1}};
  SmallMatrix inverses_[2];
  int active_ = 0;
  bool keeps_two_ = false;
};

}  // namespace vbi
