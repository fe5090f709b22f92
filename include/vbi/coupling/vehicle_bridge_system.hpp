#pragma once
/// \file
/// The coupled vehicle–bridge system, x = [u_b (bridge free DOFs); q (vehicle DOFs)], for one
/// vehicle or several at once (traffic.hpp: q stacks the vehicles' DOFs, the sums run over every
/// wheel of every vehicle, each at its own position and signed speed):
///
///   M_b ü + C_b u̇ + K_b u = Σ_i N_i (F_i − W_i)            (bridge, upward positive)
///   M_v q̈ + C_s q̇ + K_s q = −Σ_i e_i F_i                   (vehicle; C_s, K_s: suspension only)
///   F_i = k_ti (y_ui − w_i − r_i) + c_ti (ẏ_ui − ẇ_i − ṙ_i)  (tyre force, tension positive)
///   w_i = N_i·u,  ẇ_i = N_i·u̇ + v N_i'·u  (convective term),  ṙ_i = v r'(x_i),  v = v_k(t)
///   (the signed velocity of wheel i's vehicle k: negative right to left)
///
/// with N_i the Hermite location vector of axle i (zero off the bridge) and W_i its static load.
/// Contact force (compression positive): P_i = W_i − F_i. docs/theory.md §1.1.
///
/// The solve is the performance heart. The effective matrix is
///   [ A_b + Σ N_i g_iᵀ    −Σ κ_i N_i e_iᵀ ]      A_b = cm M_b + cc C_b + ck K_b (constant, SPD)
///   [ −Σ e_i g_iᵀ          A_v            ]      κ_i = cc c_ti + ck k_ti,  g_i = κ_i N_i + ck c_ti
///   v N_i'
/// (unsymmetric once c_t > 0). A_b is factorised ONCE by CHOLMOD; each step the wheel terms are
/// removed exactly by a Schur complement on the vehicle DOFs and one auxiliary unknown per wheel
/// on the bridge, q_i = g_iᵀ x_b − κ_i y_ui:
///   X0 = A_b⁻¹ b_b,  Y_i = A_b⁻¹ N_i              (one CHOLMOD solve with 1 + n_wheels columns)
///   [A_v − Σ κ_i e_i e_iᵀ   −E     ] [x_v]   [b_v    ]
///   [diag(κ) Eᵀ             I + G  ] [q  ] = [gᵀ X0 ],   G_ij = g_iᵀ Y_j
///   x_b = X0 − Σ Y_j q_j.
/// That system is reduced once more onto the wheels on the bridge: A'_v = A_v − Σ κ_i e_i e_iᵀ
/// changes only when a wheel arrives or leaves (or c changes), so its inverse is kept, and each
/// step solves only the k × k wheel block (I + G + diag(κ) Eᵀ A'_v⁻¹ E) q = gᵀX0 − diag(κ) Eᵀ A'_v⁻¹
/// b_v, then x_v = A'_v⁻¹ (b_v + E q). A'_v is the vehicles' effective matrix without the tyres
/// on the deck: mass-dominated in a dynamic step and well conditioned; where it is not (a static
/// step, c_m = 0, leaves a vehicle floating), the (n_v + k)² system above is solved by LU.
/// No refactorisation and no allocation in the time loop. While no axle is on the bridge and the
/// bridge is at rest, the bridge solve is skipped: only the vehicle is integrated.

#include <Eigen/LU>
#include <limits>
#include <memory>
#include <vector>

#include "vbi/coupling/band_bridge_solver.hpp"
#include "vbi/coupling/bridge_solver.hpp"
#include "vbi/coupling/crossing_system.hpp"
#include "vbi/coupling/traffic.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/vehicle/vehicle.hpp"
#include "vbi/vehicle/vehicle_motion.hpp"

namespace vbi {

class VehicleBridgeSystem final : public CrossingSystem {
 public:
  /// `bridge`, `vehicle` and `road` must outlive the system. `shared_solver`, if given, is the
  /// bridge's solver kept from earlier crossings of the same bridge (and the same thread): its
  /// factorisation is reused when the step's coefficients are the same, so a study factorises
  /// each bridge once per thread, not once per crossing. It must be a solver of `bridge` and
  /// outlive the system; otherwise the system builds its own (make_bridge_solver's default).
  /// What a crossing records is a recorder's (recording/vehicle_crossing_recorder.hpp): it reads
  /// the system through bridge(), traffic(), road(), n_bridge_dofs(), axle_position() and
  /// contact_force().
  VehicleBridgeSystem(const Bridge& bridge, const Vehicle& vehicle, const RoadProfile& road,
                      const VehicleMotion& motion, BridgeSolver* shared_solver = nullptr);
  /// Several vehicles at once (the Traffic is copied; its vehicles must outlive the system), on
  /// one road profile along x.
  VehicleBridgeSystem(const Bridge& bridge, const Traffic& traffic, const RoadProfile& road,
                      BridgeSolver* shared_solver = nullptr);

  Index n_dofs() const override { return n_bridge_ + traffic_.n_dofs(); }
  Index n_bridge_dofs() const { return n_bridge_; }
  Index vehicle_offset() const { return n_bridge_; }  ///< index of the first vehicle DOF

  void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                VectorRef r) override;
  void apply(const EffectiveCoefficients& c, double t, ConstVectorRef x, VectorRef y) override;
  void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override;
  /// Two: the bridge's solver keeps two factorisations and the vehicles two reduced inverses.
  void keep_coefficient_sets(int count) override;
  /// The coupled solve in parts, for a caller that takes the bridge's solves with A_b into passes
  /// of its own (the fused step of large_bridge/, docs/theory.md §4.8): the operations of
  /// residual() and solve() in their order, so the same bits.
  /// 1. The vehicles' part of the residual at t, r_v (n_dofs() − n_bridge_dofs() entries), each
  ///    wheel's load on the deck appended to `deck_loads` as point loads of a sweep's force column
  ///    (column 0) instead of scattered into r_b. Allocates nothing once `deck_loads` has room for
  ///    four entries a wheel.
  void vehicle_residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                        VectorRef r_v, std::vector<BandBridgeSolver::SweepEntry>& deck_loads);
  /// 2. The solve's set-up for (c, t) and the vehicles' right-hand side b_v: the wheels on the
  ///    bridge (wheels_on()), the vehicles' reduced system, and the bridge's factor for c.
  void begin_split_solve(const EffectiveCoefficients& c, double t, ConstVectorRef b_v);
  /// 3. Its end, from x0 = A_b⁻¹ b_b and the wheel columns A_b⁻¹ N_j (wheel_column(j)): writes
  ///    x_v and returns the wheel unknowns q, one a wheel on (valid until the next solve); the
  ///    bridge's part is x0 − Σ_j q_j A_b⁻¹ N_j.
  const double* finish_split_solve(const EffectiveCoefficients& c, double t, ConstVectorRef b_v,
                                   ConstVectorRef x0, VectorRef x_v);
  /// The wheels on the bridge at the last solve's time (global wheel indices, ascending).
  const std::vector<int>& wheels_on() const { return wheels_on_; }
  /// Where the split solve's caller puts A_b⁻¹ N_j of the j-th wheel on (n_bridge_dofs() values).
  double* wheel_column(int j) { return solution_columns_.col(1 + j).data(); }
  /// Each wheel's place on the deck at the time of the last locate_wheels() (global wheel index).
  const std::vector<BeamLocation>& wheel_locations() const { return wheel_locations_; }
  /// The bridge's solver (shared or the system's own).
  const BridgeSolver& bridge_solver() const { return bridge_solver_; }

  /// When the last wheel of the last vehicle leaves the bridge [s].
  double exit_time() const override;
  /// n_vehicle_only_solves: steps whose solve skipped the bridge (no axle on it, bridge at rest).
  SystemCounters counters() const override {
    return {bridge_solver_.n_factorizations() - factorizations_before_, n_vehicle_only_solves_};
  }
  /// The bound of coupling/growth_bounds.hpp: bridge, vehicle on rigid ground, and each tyre
  /// between its axle and the deck.
  double highest_circular_frequency() const override;
  const Vector& displacement_bounds() const override { return bounds_; }
  std::string describe_dof(Index i) const override;

  /// x of global wheel i at t [m] (vehicle 1's axles first).
  double axle_position(int i, double t) const { return traffic_.wheel_position(i, t); }
  /// Fills wheel_locations_ for time t [s], unless they are already for t.
  void locate_wheels(double t);
  /// The full coupled effective matrix (cm M + cc C(t) + ck K(t)) as one sparse matrix — what
  /// the Schur-complement solve avoids forming. For cross-checks and the naive baseline of the
  /// benchmarks only; allocates.
  SparseMatrix assemble_effective_matrix(const EffectiveCoefficients& c, double t) const;

  /// Contact force P_i = W_i − F_i [N] (compression positive) of global wheel i for state
  /// (u, v) at t.
  double contact_force(int i, double t, ConstVectorRef u, ConstVectorRef v) const;
  const Bridge& bridge() const { return bridge_; }
  const Vehicle& vehicle() const { return traffic_.vehicle(0); }  ///< vehicle 1
  const Traffic& traffic() const { return traffic_; }
  const RoadProfile& road() const { return road_; }

 private:
  /// Tyre force F_i (tension positive) and, for the solve, the wheel's location.
  double tyre_force(int i, double t, const BeamLocation& loc, ConstVectorRef u,
                    ConstVectorRef v) const;

  // The vehicle's dense algebra: its matrices, A_v for the last coefficients and, for each
  // number k of wheels on the bridge, the (n_v + k)² Schur system of the solve with its LU and
  // vectors, all sized at construction (no allocation in the time loop, any number of axles).
  // Up to small_capacity rows the storage is fixed-capacity (inline buffers, small products
  // inlined: the seed vehicles' speed); above, heap storage sized once.
  static constexpr int small_capacity = 24;
  /// The largest 1-norm condition number of A'_v for the reduced solve (see the file comment).
  static constexpr double reduced_condition_limit = 1e8;
  using SmallMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, small_capacity, small_capacity>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, small_capacity, 1>;
  template <class DenseMatrix, class DenseVector>
  struct DenseAlgebra {
    using Column = DenseVector;
    explicit DenseAlgebra(const Traffic& traffic);
    DenseAlgebra(const DenseAlgebra&) = delete;  // reduced_active points into it
    DenseAlgebra& operator=(const DenseAlgebra&) = delete;
    /// A_v = cm M_v + cc C_v + ck K_v, recomputed only when c changes.
    const DenseMatrix& effective(const EffectiveCoefficients& c);
    DenseMatrix mass, damping, stiffness, suspension_damping, suspension_stiffness;
    EffectiveCoefficients effective_for{-1, -1, -1};
    DenseMatrix effective_matrix;
    std::vector<DenseMatrix> schur;                    ///< [k]: (n_v + k) × (n_v + k)
    std::vector<Eigen::PartialPivLU<DenseMatrix>> lu;  ///< [k]
    std::vector<DenseVector> rhs, solution;            ///< [k]: n_v + k
    DenseVector vehicle_force;                         ///< n_v

    /// Makes reduced_inverse() A'_v⁻¹ for the wheels `on` (global wheel indices) and c; false
    /// when A'_v is too ill-conditioned for the reduced solve (then the full LU is used).
    bool prepare_reduced(const EffectiveCoefficients& c, const Traffic& traffic,
                         const std::vector<int>& on);
    /// A'_v for one coefficient set and one set of wheels on the bridge.
    struct Reduced {
      DenseMatrix matrix, inverse;                ///< A'_v and its inverse (n_v × n_v)
      Eigen::PartialPivLU<DenseMatrix> lu;        ///< of A'_v, sized n_v
      EffectiveCoefficients made_for{-1, -1, -1};  ///< c of inverse
      std::vector<int> wheels;                    ///< the wheels on of inverse
      bool usable = false;
      void size(const Traffic& traffic);
    };
    /// The last A'_v, and where two coefficient sets are kept (keep_two_reduced) the one
    /// before: prepare_reduced switches between them as the sets alternate.
    Reduced reduced[2];
    Reduced* reduced_active = &reduced[0];
    bool reduced_two = false;
    void keep_two_reduced(const Traffic& traffic);
    const DenseMatrix& reduced_inverse() const { return reduced_active->inverse; }
    DenseVector reduced_solution;                            ///< A'_v⁻¹ b_v (n_v)
    std::vector<DenseMatrix> wheel_block;                    ///< [k]: k × k
    std::vector<Eigen::PartialPivLU<DenseMatrix>> wheel_lu;  ///< [k]
    std::vector<DenseVector> wheel_rhs, wheel_solution;      ///< [k]: k
  };
  using SmallAlgebra = DenseAlgebra<SmallMatrix, SmallVector>;
  using LargeAlgebra = DenseAlgebra<Matrix, Vector>;
  template <class Algebra>
  void residual_with(Algebra& algebra, double t, ConstVectorRef u, ConstVectorRef v,
                     ConstVectorRef a, VectorRef r);
  /// The vehicles' part of the residual: r_v, and each wheel's load on the deck scattered into
  /// r_b or, with `deck_loads`, appended to it as point loads of a sweep's force column.
  template <class Algebra>
  void vehicle_residual(Algebra& algebra, double t, ConstVectorRef u, ConstVectorRef v,
                        ConstVectorRef a, VectorRef r_v, VectorRef r_b,
                        std::vector<BandBridgeSolver::SweepEntry>* deck_loads);
  /// The solve's start: the wheels on the bridge at t (wheels_on_), A'_v (or the full Schur
  /// system with b_v) for them; returns whether the reduced solve is used.
  template <class Algebra>
  bool begin_solve(Algebra& algebra, const EffectiveCoefficients& c, double t, ConstVectorRef b_v);
  /// The wheel block, given x0 = A_b⁻¹ b_b and the wheel columns A_b⁻¹ N_j (solution_columns_):
  /// x_v, and q returned (file comment).
  template <class Algebra>
  const typename Algebra::Column& solve_wheels(Algebra& algebra, const EffectiveCoefficients& c,
                                               double t, bool reduced, ConstVectorRef b_v,
                                               ConstVectorRef x0, VectorRef x_v);
  template <class Algebra>
  void apply_with(Algebra& algebra, const EffectiveCoefficients& c, double t, ConstVectorRef x,
                  VectorRef y);
  template <class Algebra>
  void solve_with(Algebra& algebra, const EffectiveCoefficients& c, double t, ConstVectorRef b,
                  VectorRef x);

  const Bridge& bridge_;
  Traffic traffic_;
  const RoadProfile& road_;
  Index n_bridge_;
  std::unique_ptr<BridgeSolver> own_solver_;  ///< when no shared solver is given
  BridgeSolver& bridge_solver_;
  /// bridge_solver_.band() (every beam's), whose products and solves the hot path calls
  /// directly: no virtual call a step.
  BandBridgeSolver* band_solver_;
  long factorizations_before_;  ///< the shared solver's count at construction
  Vector bounds_;               ///< per DOF [m or rad], coupling/growth_bounds.hpp

  std::unique_ptr<SmallAlgebra> small_;  ///< exactly one of small_ and large_ is set
  std::unique_ptr<LargeAlgebra> large_;

  // Solve workspace, sized once.
  Matrix rhs_columns_;  ///< [b_b, N_1, .., N_k] (n_bridge × (1 + n_axles))
  Matrix solution_columns_;
  std::vector<const double*> column_inputs_;  ///< the band path's solve: b_b, then N_1 .. N_k
  std::vector<double*> column_outputs_;       ///< x_b, then A⁻¹ N_1 .. A⁻¹ N_k
  std::vector<double> term_scales_;           ///< a small bridge's update: q_j N_j,a
  std::vector<const double*> term_columns_;   ///< and the columns of A⁻¹ they scale
  /// Each wheel's place on the beam at located_at_ [s] (NaN: none yet). A step's residual and
  /// solve evaluate the same time: the wheels are located once for both.
  std::vector<BeamLocation> wheel_locations_;
  double located_at_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<int> wheels_on_;        ///< indices of the wheels on the bridge
  std::vector<double> wheel_speeds_;  ///< signed speed of each wheel on the bridge [m/s]
  long n_vehicle_only_solves_ = 0;
  bool split_reduced_ = false;  ///< begin_split_solve()'s choice of the reduced wheel block
};

}  // namespace vbi
