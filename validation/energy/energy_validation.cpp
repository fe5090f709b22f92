// Energy balance of the coupled FE crossing (no dissipation anywhere): quarter car T1 masses and
// stiffnesses (docs/theory.md §1.2) with c_s = c_t = 0, undamped bridge (ζ = 0), smooth road,
// 20 m/s, front axle at the left support at t = 0, to the exit. Reference: the exact balance below,
// derived from the equations the FE solves (include/vbi/coupling/vehicle_bridge_system.hpp,
// docs/theory.md §1.1); the discrete solution must satisfy it up to the time-discretisation error.
//
// Equations (upward +, vehicle DOFs from static equilibrium on a rigid road, r = 0):
//   M_b ü + K_b u = Σ_i N_i (F_i − W_i),   M_v q̈ + K_s q = −Σ_i e_i F_i,
//   F_i = k_ti (y_ui − w_i) (tyre force, tension +),  w_i = N_i(x_i(t))·u,  x_i = x_0 + v t − s_i.
// Energies: E_b = ½uᵀK_b u + ½u̇ᵀM_b u̇, E_v = ½q̇ᵀM_v q̇ + ½qᵀK_s q, E_t = Σ ½F_i²/k_ti.
// (Gravity and the static spring preloads cancel in the vehicle's energy measured from static
// equilibrium, except through the tyre preload W_i acting on the moving contact point.)
// Rates: dE_b/dt = u̇ᵀΣN_i(F_i − W_i); dE_v/dt = −Σ ẏ_ui F_i; dE_t/dt = Σ F_i (ẏ_ui − ẇ_i) with the
// contact-point rate ẇ_i = N_i·u̇ + v N_i'·u (the point moves: convective term). Summing, the
// F_i N_i·u̇ and F_i ẏ_ui terms cancel:
//   d(E_b + E_v + E_t)/dt = Π_A = −Σ W_i N_i·u̇ − Σ F_i v N_i'·u        (form A)
// = power of the static axle loads on the bridge's material velocity at the contact (W_i
// downward, −W_i N_i·u̇) plus the convective term: the tyre's lower end slides along the deflected
// bridge at speed v. With −W_i N_i·u̇ = −d(W_i w_i)/dt + W_i v N_i'·u, equivalently
//   d(E_b + E_v + E_t + Σ W_i w_i)/dt = Π_B = Σ P_i v w_i',  P_i = W_i − F_i   (form B)
// (Σ W_i w_i: potential of the static loads riding on the deflection; Π_B: work of the horizontal
// traction that keeps v constant on the slope w' under the contact force P_i).
//
// Check: R(t) = E(t) − E(0) − ∫_0^t Π dt' with the power integrated by the trapezoid rule on the
// integrator's own states, max over 0 ≤ t < exit (the exit sample is excluded: the power drops
// there from −F v w'(L) to 0 and which side x = L lands on is a matter of rounding), relative to
// max_t (E_b + E_v + E_t) = 63.55 J. Measured (Δt = 2, 1, 0.5, 0.25, 0.125 ms):
//   Newmark avg. acc.: form A 7.43e-5, 1.93e-5, 4.97e-6, 1.26e-6, 3.07e-7 (order 1.95–2.03);
//                      form B 2.68e-5 … 1.04e-7 (order 2.00);
//   Wilson θ = 1.420815: form A 2.39e-4, 6.25e-5, 1.65e-5, 4.49e-6, 1.18e-6 (order 1.88–1.94);
//                      form B 1.92e-4 … 8.96e-7 (order 1.91–1.98).
// Newmark conserves ½uᵀKu + ½u̇ᵀMu̇ exactly only for time-invariant systems; here the contact moves,
// so its residual is O(Δt²) like Wilson's (whose numerical dissipation is O(Δt³) per cycle).
// Tolerances: R < 3e-5 (Newmark) and < 1e-4 (Wilson) at 1 ms; order of each halving ≥ 1.9
// (Newmark), ≥ 1.85 (Wilson). Leaving out the convective term leaves R ≈ 1.1e-3 at every Δt
// (checked > 50 × the residual at 0.125 ms): the balance needs it.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/time/time_loop.hpp"

using namespace vbi;

namespace {

/// The quarter car of config.ini, or (`articulated`) the tractor–semitrailer preset with every
/// dashpot removed (tractor_semitrailer_undamped.ini: two bodies hinged at the fifth wheel, five
/// axles) on the same bridge, its front axle at the left support at t = 0.
Scenario make_scenario(const std::string& integrator, double dt, bool articulated = false) {
  Config config =
      Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/energy/config.ini", {});
  config.set("solver.integrator", integrator);
  config.set("solver.dt", format_number(dt));
  if (!articulated) return read_scenario(config);
  RunSpec p = read_parameters(config);
  p.vehicle.model = "file";
  p.vehicle.file = std::string(VBI_SOURCE_DIR) + "/validation/energy/tractor_semitrailer_undamped.ini";
  // The file's values, not the quarter car's changes; the same gravity.
  const std::optional<double> gravity = p.vehicle.changes.gravity;
  p.vehicle.changes = VehicleChanges{};
  p.vehicle.changes.gravity = gravity;
  return to_scenario(p);
}

struct Sample {
  double t = 0;
  double mechanical = 0;      ///< E_b + E_v + E_t [J]
  double load_potential = 0;  ///< Σ W_i w_i [J]
  // Per axle: its terms of the powers and where it is (the powers jump when an axle enters or
  // leaves the span, where w' ≠ 0: the work is integrated from the crossing of the support).
  std::vector<double> power_a;         ///< Π_A [W]
  std::vector<double> power_b;         ///< Π_B [W]
  std::vector<double> power_material;  ///< Π_A without the convective term [W]
  std::vector<double> position;        ///< x_i [m]
  std::vector<bool> on;                ///< 0 <= x_i <= L
};

/// Energies and powers of every state the integrator produces.
class EnergyRecorder final : public Observer {
 public:
  EnergyRecorder(const VehicleBridgeSystem& system, double speed)
      : system_(system), speed_(speed) {}

  void observe(const State& s) override {
    const Bridge& bridge = system_.bridge();
    const Vehicle& vehicle = system_.vehicle();
    const Index nb = system_.n_bridge_dofs();
    const auto u = s.u.head(nb), u_rate = s.v.head(nb);
    const auto q = s.u.tail(vehicle.n_dofs()), q_rate = s.v.tail(vehicle.n_dofs());
    Sample x;
    x.t = s.t;
    const int n = vehicle.n_axles();
    x.power_a.assign(n, 0.0);
    x.power_b.assign(n, 0.0);
    x.power_material.assign(n, 0.0);
    x.position.assign(n, 0.0);
    x.on.assign(n, false);
    x.mechanical = 0.5 * u.dot(bridge.stiffness() * u) + 0.5 * u_rate.dot(bridge.mass() * u_rate) +
                   0.5 * q_rate.dot(vehicle.mass() * q_rate) +
                   0.5 * q.dot(vehicle.suspension_stiffness() * q);
    for (int i = 0; i < vehicle.n_axles(); ++i) {
      const BeamLocation loc =
          bridge.beam().locate(system_.axle_position(i, s.t));  // N = 0 off the span
      const double w = loc.interpolate(u), w_material_rate = loc.interpolate(u_rate);
      const double slope = loc.interpolate_slope(u);
      const double k_t = vehicle.axle(i).tyre_stiffness;
      const double f = k_t * (q[vehicle.axle_dof(i)] - w);
      const double weight = vehicle.static_axle_loads()[i];
      x.mechanical += 0.5 * f * f / k_t;
      x.load_potential += weight * w;
      x.power_material[i] = -weight * w_material_rate;
      x.power_a[i] = -weight * w_material_rate - f * speed_ * slope;
      x.power_b[i] = (weight - f) * speed_ * slope;
      x.position[i] = system_.axle_position(i, s.t);
      x.on[i] = loc.on_beam;
    }
    samples.push_back(x);
  }

  std::vector<Sample> samples;

 private:
  const VehicleBridgeSystem& system_;
  double speed_;
};

struct Residuals {
  double form_a = 0, form_b = 0, without_convective = 0;  ///< max |R| / max E
  double max_energy = 0;                                  ///< [J]
};

Residuals energy_residuals(const std::string& integrator, double dt, bool articulated = false) {
  const Scenario s = make_scenario(integrator, dt, articulated);
  const Bridge bridge(s.beam, s.damping);
  const Vehicle vehicle(*vehicle_of(s));
  const SmoothRoad road;
  VehicleBridgeSystem system(bridge, vehicle, road, s.motion);
  const auto stepper = make_integrator(s.solver.integrator);
  State state;
  state.u = Vector::Zero(system.n_dofs());
  state.v = Vector::Zero(system.n_dofs());
  EnergyRecorder recorder(system, s.motion.speed);
  const double end = crossing_end_time(s);
  integrate(system, *stepper, state, dt, step_count(end, dt), recorder);

  Residuals r;
  double work_a = 0, work_b = 0, work_material = 0;
  const Sample& first = recorder.samples.front();
  for (std::size_t k = 0; k < recorder.samples.size(); ++k) {
    const Sample& x = recorder.samples[k];
    if (x.t > end - 1e-9) break;
    if (k > 0) {
      const Sample& p = recorder.samples[k - 1];
      const double h = x.t - p.t;
      for (std::size_t i = 0; i < x.on.size(); ++i) {
        // Trapezoid while the axle stays on the span; over a step in which it enters (leaves),
        // its power from (until) the time it crosses the support, taken at the step's end
        // (start): a local error O(Δt²) at each of the few crossings.
        double wp = 0.5, wx = 0.5;
        if (p.on[i] != x.on[i]) {
          const double support = x.on[i] ? (p.position[i] < 0.0 ? 0.0 : s.beam.total_length())
                                         : (x.position[i] < 0.0 ? 0.0 : s.beam.total_length());
          const double fraction = (x.position[i] - support) / (x.position[i] - p.position[i]);
          wp = x.on[i] ? 0.0 : 1.0 - fraction;
          wx = x.on[i] ? fraction : 0.0;
        } else if (!x.on[i]) {
          continue;
        }
        work_a += h * (wp * p.power_a[i] + wx * x.power_a[i]);
        work_b += h * (wp * p.power_b[i] + wx * x.power_b[i]);
        work_material += h * (wp * p.power_material[i] + wx * x.power_material[i]);
      }
    }
    const double de = x.mechanical - first.mechanical;
    r.max_energy = std::max(r.max_energy, x.mechanical);
    r.form_a = std::max(r.form_a, std::abs(de - work_a));
    r.form_b = std::max(r.form_b, std::abs(de + x.load_potential - first.load_potential - work_b));
    r.without_convective = std::max(r.without_convective, std::abs(de - work_material));
  }
  r.form_a /= r.max_energy;
  r.form_b /= r.max_energy;
  r.without_convective /= r.max_energy;
  return r;
}

}  // namespace

TEST_CASE("energy: balance of the undamped crossing closes at the integrator's order",
          "[validation]") {
  const std::vector<double> steps{2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4};
  for (const std::string integrator : {"newmark", "wilson"}) {
    std::vector<Residuals> r;
    for (const double dt : steps) r.push_back(energy_residuals(integrator, dt));
    const bool newmark = integrator == "newmark";
    INFO(integrator << " at 1 ms: residual form A " << r[1].form_a << ", form B " << r[1].form_b
                    << ", without the convective term " << r[1].without_convective
                    << "; max energy " << r[1].max_energy << " J");
    CHECK(r[1].max_energy == Approx(63.55).epsilon(2e-3));
    CHECK(r[1].form_a < (newmark ? 3e-5 : 1e-4));
    CHECK(r[1].form_b < (newmark ? 3e-5 : 1e-4));
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
      const double pa = std::log2(r[k].form_a / r[k + 1].form_a),
                   pb = std::log2(r[k].form_b / r[k + 1].form_b);
      INFO("dt " << steps[k] << " -> " << steps[k + 1] << ": form A " << r[k].form_a << " -> "
                 << r[k + 1].form_a << " (order " << pa << "), form B " << r[k].form_b << " -> "
                 << r[k + 1].form_b << " (order " << pb << ")");
      CHECK(pa >= (newmark ? 1.9 : 1.85));
      CHECK(pb >= (newmark ? 1.9 : 1.85));
    }
    // The convective term is part of the balance: without it the residual does not fall.
    INFO("without the convective term at 0.125 ms: " << r.back().without_convective);
    CHECK(r.back().without_convective > 50 * r.back().form_a);
    CHECK(r.back().without_convective > 1e-3);
  }
}

// The same balance for a multibody vehicle: the tractor–semitrailer (two pitching bodies hinged at
// the fifth wheel, the semitrailer's bounce eliminated by the hinge; five axles, all on the bridge
// at once for part of the run) without dashpots, on the undamped bridge. The equations are those
// above with q the vehicle's DOFs after the hinge's elimination (M_v = TᵀMT, K_s = TᵀK_sT): the
// hinge does no work, so the balance holds unchanged. Each axle's power jumps where it crosses a
// support (w' ≠ 0 there), ten times in the run: the work is integrated from (until) the crossing
// (EnergyRecorder), which keeps the residual O(Δt²). Measured (Δt = 2, 1, 0.5, 0.25, 0.125 ms),
// relative to max E = 118.1 J:
//   Newmark: form A 4.36e-5, 1.11e-5, 4.86e-6, 1.25e-6, 1.95e-7 (mean order 1.95),
//            form B 4.57e-5, 9.46e-6, 1.47e-6, 3.63e-7, 1.48e-7 (mean order 2.07);
//   Wilson:  form A 1.58e-4, 3.63e-5, 1.49e-5, 4.87e-6, 8.87e-7 (mean order 1.87),
//            form B 1.61e-4, 3.22e-5, 9.12e-6, 3.67e-6, 7.21e-7 (mean order 1.95).
// The order of single halvings scatters (1.2–2.7): the residual is a maximum over the run, and
// where it is reached moves between the axles' crossings. So the test takes the mean order over
// the four halvings. Tolerances: at 1 ms R < 2e-5 (Newmark), 8e-5 (Wilson); mean order ≥ 1.8;
// without the convective term the residual must not fall (> 50 × R at 0.125 ms).
TEST_CASE("energy: the balance closes for the articulated tractor-semitrailer",
          "[validation]") {
  const std::vector<double> steps{2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4};
  for (const std::string integrator : {"newmark", "wilson"}) {
    std::vector<Residuals> r;
    for (const double dt : steps) r.push_back(energy_residuals(integrator, dt, true));
    const bool newmark = integrator == "newmark";
    const double mean_order_a = std::log2(r.front().form_a / r.back().form_a) / 4;
    const double mean_order_b = std::log2(r.front().form_b / r.back().form_b) / 4;
    INFO(integrator << " at 1 ms: residual form A " << r[1].form_a << ", form B " << r[1].form_b
                    << "; max energy " << r[1].max_energy << " J; mean order A " << mean_order_a
                    << ", B " << mean_order_b << "; without the convective term at 0.125 ms "
                    << r.back().without_convective);
    CHECK(r[1].max_energy == Approx(118.1).epsilon(2e-3));
    CHECK(r[1].form_a < (newmark ? 2e-5 : 8e-5));
    CHECK(r[1].form_b < (newmark ? 2e-5 : 8e-5));
    CHECK(mean_order_a >= 1.8);
    CHECK(mean_order_b >= 1.8);
    CHECK(r.back().without_convective > 50 * r.back().form_a);
  }
}
