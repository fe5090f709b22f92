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

Scenario make_scenario(const std::string& integrator, double dt) {
  Config config =
      Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/energy/config.ini", {});
  config.set("solver.integrator", integrator);
  config.set("solver.dt", format_number(dt));
  return read_scenario(config);
}

struct Sample {
  double t = 0;
  double mechanical = 0;      ///< E_b + E_v + E_t [J]
  double load_potential = 0;  ///< Σ W_i w_i [J]
  double power_a = 0;         ///< Π_A [W]
  double power_b = 0;         ///< Π_B [W]
  double power_material = 0;  ///< Π_A without the convective term [W]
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
      x.power_material += -weight * w_material_rate;
      x.power_a += -weight * w_material_rate - f * speed_ * slope;
      x.power_b += (weight - f) * speed_ * slope;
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

Residuals energy_residuals(const std::string& integrator, double dt) {
  const Scenario s = make_scenario(integrator, dt);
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
      work_a += 0.5 * h * (x.power_a + p.power_a);
      work_b += 0.5 * h * (x.power_b + p.power_b);
      work_material += 0.5 * h * (x.power_material + p.power_material);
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
