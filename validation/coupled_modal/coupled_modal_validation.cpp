// Coupled vehicle–bridge crossing (FE: 20 Hermite beam elements + rigid-body vehicle, Wilson-θ /
// Newmark) against the independent modal-superposition reference of
// validation/common/modal_vbi_reference.hpp (exact sine modes + CVODE at rtol 1e-11; shares no
// code with include/vbi). docs/theory.md §1.1 (equations), §1.2 (T1 quarter car, T2 half car with
// d = ±2.75 m), §3.2 (Biggs' model generalised to N modes), §3.3 (T1/T2 table, FE figures), §8.5
// (tolerances).
//
// Problem: seed bridge (L = 15 m, EJ = 3.5e10 · 0.5273 N m², μ = 28 125 kg/m), smooth road,
// v = 20 m/s, front axle at the left support at t = 0 (one case starts at x = −10 m on the
// approach), record until the rear axle leaves. Bridge damping ζ = 0 or Rayleigh 3 % on modes 1, 2;
// the reference gets the SAME C = αM + βK (the FE's α, β) on its exact modes, ζ_j = α/(2ω_j) +
// βω_j/2. Reference: 20 modes (N = 20 vs 40 changes the compared quantities by ≤ 3e-4,
// docs/theory.md §3.3, far below the FE differences measured here).
//
// Measure: max_t |FE − ref| / max_t |ref| over the crossing (every FE step) of the midspan
// deflection w(L/2), the body bounce acceleration y_s'' (and pitch θ'' for T2), and each axle
// acceleration y_u''. (With tyre damping the accelerations jump at an axle entry/exit; the one
// sample exactly at each such instant is not compared, see run_case.)
// Tolerances (docs/theory.md §8.5): w, y_s'' and θ'' within 0.2 %, y_u'' within 3 % at Δt = 1 ms
// for Wilson θ = 1.420815 and Newmark average acceleration — met by every case EXCEPT the T2 axles
// on the undamped bridge (measured 4.55 % Wilson, 3.35 % Newmark; 4.82 % / 3.65 % with tyre
// damping), a time-step error (identical with 40 and 80 elements; 2.09 % / 1.24 % at 0.5 ms,
// 0.77 % / 0.49 % at 0.25 ms): bound 5.5 % there at 1 ms. At Δt = 0.5 ms every quantity is smaller
// than at 1 ms and below w 1e-3, y_s'' and θ'' 4e-4, y_u'' 2.6e-2 (measured maxima 8.1e-4, 3.2e-4,
// 2.9e-4, 2.09e-2). The Wilson T1 figures quoted in docs/theory.md §3.3 are reproduced to their two
// digits. Also: tyre damping c_t = 2e3 N s/m (the convective term v ∂w/∂x in the contact velocity),
// and a start on the approach (vehicle.start = −10 m), same tolerances; the approach start must
// equal the start-at-the-support history delayed by 0.5 s (to round-off for Newmark, to O(Δt²) for
// Wilson). All measured numbers: validation/README.md.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "common/modal_vbi_reference.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

struct Case {
  bool half = false;  ///< T2 half car instead of T1 quarter car
  double zeta = 0.0;  ///< Rayleigh ratio on modes 1, 2 [-]
  std::string integrator = "wilson";
  double dt = 1e-3;           ///< [s]
  double start = 0.0;         ///< front-axle position at t = 0 [m]
  double tyre_damping = 0.0;  ///< c_t [N s/m]
};

std::string describe(const Case& c) {
  return std::string(c.half ? "T2" : "T1") + " zeta " + format_number(c.zeta) + " " + c.integrator +
         " dt " + format_number(c.dt) + " start " + format_number(c.start) + " c_t " +
         format_number(c.tyre_damping);
}

Scenario make_scenario(const Case& c) {
  Config config = Config::from_sources(
      std::string(VBI_SOURCE_DIR) + "/validation/coupled_modal/config.ini", {});
  config.set("vehicle.model", c.half ? "half_car" : "quarter_car");
  config.set("bridge.damping_ratio", format_number(c.zeta));
  config.set("solver.integrator", c.integrator);
  config.set("solver.dt", format_number(c.dt));
  config.set("vehicle.start", format_number(c.start));
  config.set("vehicle.tyre_damping", format_number(c.tyre_damping));
  return read_scenario(config);
}

/// The same problem for the modal reference: beam, the FE's Rayleigh α, β on the exact modes, the
/// vehicle data of the scenario (data only; the reference writes its own equations).
ref::ModalVbiProblem reference_problem(const Scenario& s, const Bridge& bridge, int n_modes) {
  ref::ModalVbiProblem p;
  p.beam = {s.beam.span_lengths.front(), s.beam.youngs_modulus * s.beam.second_moment_of_area,
            s.beam.mass_per_length};
  p.n_modes = n_modes;
  p.damping_ratio = ref::rayleigh_damping_ratio(
      p.beam, ref::RayleighCoefficients{bridge.rayleigh().alpha, bridge.rayleigh().beta});
  p.vehicle.body_mass = vehicle_of(s)->body_mass;
  p.vehicle.pitch_inertia = vehicle_of(s)->body_pitch_inertia;
  p.vehicle.has_pitch = vehicle_of(s)->pitch;
  for (const Axle& a : vehicle_of(s)->axles) {
    ref::Axle r;
    r.offset = a.offset;
    r.unsprung_mass = a.unsprung_mass;
    r.suspension_stiffness = a.suspension_stiffness;
    r.suspension_damping = a.suspension_damping;
    r.tyre_stiffness = a.tyre_stiffness;
    r.tyre_damping = a.tyre_damping;
    p.vehicle.axles.push_back(r);
  }
  p.speed = s.motion.speed;
  p.front_axle_start = s.motion.start;
  p.gravity = vehicle_of(s)->gravity;
  return p;
}

/// The reference is sampled on this grid; FE steps of 1, 0.5 and 0.25 ms land on it.
constexpr double reference_rate = 4000.0;                // [1/s]
constexpr double reference_step = 1.0 / reference_rate;  // [s]

/// One reference solve per physical problem (integrator and Δt do not change it).
class References {
 public:
  const ref::ModalVbiHistory& get(const Case& c) {
    const auto key = std::make_tuple(c.half, c.zeta, c.start, c.tyre_damping);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    const Scenario s = make_scenario(c);
    const Bridge bridge(s.beam, s.damping);
    const double end = crossing_end_time(s);
    // Times k/4000 (not k·2.5e-4), so that an axle entry instant such as 15.5/20 s is the same
    // double as its grid sample and not 1e-16 s after it; and one sample past the end, so that
    // the last output time is not within rounding of the exit instant. (The reference restarts
    // CVODE at each axle entry and exit; an output time 1e-16 s after a restart makes it fail
    // with CV_TOO_CLOSE.)
    std::vector<double> times;
    for (long k = 0; k <= std::lround(end * reference_rate) + 1; ++k)
      times.push_back(k / reference_rate);
    return cache_.emplace(key, ref::solve_modal_vbi(reference_problem(s, bridge, 20), times))
        .first->second;
  }

 private:
  std::map<std::tuple<bool, double, double, double>, ref::ModalVbiHistory> cache_;
};

struct Errors {
  double deflection = 0, body = 0, pitch = 0;
  std::vector<double> axle;  ///< per axle
  double worst_axle() const {
    double m = 0;
    for (double e : axle) m = std::max(m, e);
    return m;
  }
};

/// max |a − b| / max |b| accumulator.
struct RelativeMax {
  double diff = 0, peak = 0;
  void add(double fe, double reference) {
    diff = std::max(diff, std::abs(fe - reference));
    peak = std::max(peak, std::abs(reference));
  }
  double value() const { return diff / peak; }
};

struct Run {
  CrossingResult result;
  Errors errors;
};

/// Entry and exit instants of every axle [s].
std::vector<double> axle_events(const Scenario& s) {
  std::vector<double> events;
  const double front = vehicle_of(s)->axles.front().offset;
  for (const Axle& a : vehicle_of(s)->axles)
    for (const double edge : {0.0, s.beam.total_length()})
      events.push_back((edge - (s.motion.start - (front - a.offset))) / s.motion.speed);
  return events;
}

Run run_case(const Case& c, References& references) {
  const Scenario s = make_scenario(c);
  const Bridge bridge(s.beam, s.damping);
  Run run{simulate_crossing(bridge, s, SmoothRoad()), {}};
  const ref::ModalVbiHistory& r = references.get(c);
  const HistoryTable& h = run.result.history;
  const int n_axles = static_cast<int>(vehicle_of(s)->axles.size());
  // With tyre damping the accelerations jump when an axle enters or leaves the deflected span
  // (the contact velocity gains or loses v w'(0 or L)). Exactly at those instants the reference
  // reports the left limit, the FE whichever side the rounding of x = x_0 + v t puts the wheel
  // on: those samples (one per event) are not compared. Without tyre damping every compared
  // quantity is continuous and every sample is compared.
  const std::vector<double> events = c.tyre_damping > 0.0 ? axle_events(s) : std::vector<double>{};
  RelativeMax w, body, pitch;
  std::vector<RelativeMax> axle(n_axles);
  const std::size_t it = h.column_index("t"), iw = h.column_index("bridge_mid_disp"),
                    ib = h.column_index("body_acc");
  for (std::size_t row = 0; row < h.n_rows(); ++row) {
    const double t = h(row, it);
    const auto k = static_cast<std::size_t>(std::lround(t / reference_step));
    if (!(std::abs(t - r.time.at(k)) < 1e-9))
      FAIL("FE time " << t << " is not on the reference grid");
    w.add(h(row, iw), r.midspan_displacement[k]);
    if (std::any_of(events.begin(), events.end(), [t](double e) { return std::abs(t - e) < 1e-9; }))
      continue;
    body.add(h(row, ib), r.body_acceleration[k]);
    if (vehicle_of(s)->pitch)
      pitch.add(h(row, h.column_index("body_pitch_acc")), r.pitch_acceleration[k]);
    for (int i = 0; i < n_axles; ++i)
      axle[i].add(h(row, h.column_index("axle" + std::to_string(i + 1) + "_acc")),
                  r.axle_acceleration[i][k]);
  }
  run.errors.deflection = w.value();
  run.errors.body = body.value();
  run.errors.pitch = vehicle_of(s)->pitch ? pitch.value() : 0.0;
  for (const RelativeMax& a : axle) run.errors.axle.push_back(a.value());
  // The same vehicle in both models: static axle loads agree (catches a data mismatch), and they
  // are docs/theory.md §3.3's W = 165 789 N (T1) and W_i = 86 328 N (T2).
  for (int i = 0; i < n_axles; ++i) {
    CHECK(run.result.static_axle_loads[i] == Approx(r.static_axle_load[i]).epsilon(1e-12));
    CHECK(std::round(run.result.static_axle_loads[i]) == (c.half ? 86328.0 : 165789.0));
  }
  return run;
}

std::string short_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

std::string report(const Errors& e) {
  std::string s = "w " + short_number(e.deflection) + ", y_s'' " + short_number(e.body);
  if (e.pitch > 0) s += ", theta'' " + short_number(e.pitch);
  for (std::size_t i = 0; i < e.axle.size(); ++i)
    s += ", y_u" + std::to_string(i + 1) + "'' " + short_number(e.axle[i]);
  return s;
}

/// docs/theory.md §8.5 at Δt = 1 ms: w, y_s'', θ'' within 0.2 %, y_u'' within `axle_tolerance`
/// (3 %).
void check_physics_tolerance(const Errors& e, double axle_tolerance = 3e-2) {
  CHECK(e.deflection < 2e-3);
  CHECK(e.body < 2e-3);
  CHECK(e.pitch < 2e-3);
  CHECK(e.worst_axle() < axle_tolerance);
}

Case make_case(bool half, double zeta, const std::string& integrator, double dt = 1e-3) {
  Case c;
  c.half = half;
  c.zeta = zeta;
  c.integrator = integrator;
  c.dt = dt;
  return c;
}

}  // namespace

TEST_CASE("coupled modal: T1 and T2 on a smooth road, dt = 1 ms and 0.5 ms, Wilson and Newmark",
          "[validation]") {
  References references;
  for (const bool half : {false, true})
    for (const double zeta : {0.0, 0.03})
      for (const std::string integrator : {"wilson", "newmark"}) {
        const Case c = make_case(half, zeta, integrator);
        const Run coarse = run_case(c, references);
        const Errors& e = coarse.errors;
        const Errors fine = run_case(make_case(half, zeta, integrator, 5e-4), references).errors;
        INFO(describe(c) << ": " << report(e) << "; at dt = 0.5 ms: " << report(fine));
        // The T2 axles on the undamped bridge miss the 3 % of docs/theory.md §8.5 at 1 ms (4.55 %
        // Wilson, 3.35 % Newmark): a time-step error, see the header. Bound 5.5 % at 1 ms, 2.6 % at
        // 0.5 ms.
        const bool t2_undamped = half && zeta == 0.0;
        check_physics_tolerance(e, t2_undamped ? 5.5e-2 : 3e-2);
        CHECK(coarse.result.counters.n_factorizations == 1);
        // Tighter at 0.5 ms: every quantity falls, and stays below the measured maxima + ≈ 25 %.
        CHECK(fine.deflection < e.deflection);
        CHECK(fine.body < e.body);
        CHECK(fine.pitch <= e.pitch);
        CHECK(fine.worst_axle() < e.worst_axle());
        CHECK(fine.deflection < 1e-3);
        CHECK(fine.body < 4e-4);
        CHECK(fine.pitch < 4e-4);
        CHECK(fine.worst_axle() < 2.6e-2);
      }
}

TEST_CASE("coupled modal: FE Wilson T1 reproduces the figures docs/theory.md §3.3 quotes",
          "[validation]") {
  // docs/theory.md §3.3, 20-element FE + Wilson θ = 1.420815 vs the modal T1 solution,
  // max|diff|/max|ref|: Δt = 1 ms: w 1.3e-3, y_s'' 1.2e-3, y_u'' 2.4e-2 (ζ = 0); 3.1e-4, 4.4e-4,
  // 4.7e-3 (ζ = 3 %); Δt = 0.5 ms: 5.7e-4, 3.2e-4, 8.2e-3 (ζ = 0). Agreement to the two printed
  // digits (±5 %).
  References references;
  struct Row {
    double zeta, dt, w, body, axle;
  };
  for (const Row& row :
       {Row{0.0, 1e-3, 1.3e-3, 1.2e-3, 2.4e-2}, Row{0.03, 1e-3, 3.1e-4, 4.4e-4, 4.7e-3},
        Row{0.0, 5e-4, 5.7e-4, 3.2e-4, 8.2e-3}}) {
    const Case c = make_case(false, row.zeta, "wilson", row.dt);
    const Errors e = run_case(c, references).errors;
    INFO(describe(c) << ": " << report(e));
    CHECK(e.deflection == Approx(row.w).epsilon(0.05));
    CHECK(e.body == Approx(row.body).epsilon(0.05));
    CHECK(e.axle[0] == Approx(row.axle).epsilon(0.05));
  }
}

TEST_CASE("coupled modal: tyre damping c_t = 2e3 N s/m (convective v dw/dx term)", "[validation]") {
  References references;
  for (const bool half : {false, true})
    for (const double zeta : {0.0, 0.03})
      for (const std::string integrator : {"wilson", "newmark"}) {
        Case c = make_case(half, zeta, integrator);
        c.tyre_damping = 2e3;
        const Run run = run_case(c, references);
        INFO(describe(c) << ": " << report(run.errors));
        check_physics_tolerance(run.errors, half && zeta == 0.0 ? 5.5e-2 : 3e-2);
      }
}

TEST_CASE("coupled modal: vehicle starting on the approach (vehicle.start = -10 m)",
          "[validation]") {
  // Against the reference (which starts at x_0 = −10 m too), docs/theory.md §8.5 tolerances at
  // 1 ms. And on the smooth approach the vehicle rests in equilibrium and the bridge is untouched,
  // so the history is the start-at-the-support one delayed by 10/20 s: Newmark to round-off
  // (< 1e-9, measured ≤ 5e-12). Wilson evaluates the system at t_n + θΔt, so in the step that ends
  // at the entry it already sees the wheel on the bridge (x = (θ − 1)Δt v = 8.4 mm), which the
  // start at x = 0 has no step for: an O(Δt²) difference (measured, max over w, y_s'', y_u1'':
  // 5.8e-4 at 1 ms, 1.45e-4 at 0.5 ms, order 2.0), below Wilson's own error against the reference.
  References references;
  for (const bool half : {false, true})
    for (const std::string integrator : {"wilson", "newmark"}) {
      std::vector<double> shift;
      for (const double dt : {1e-3, 5e-4}) {
        Case c = make_case(half, 0.03, integrator, dt);
        c.start = -10.0;
        const Run run = run_case(c, references);
        INFO(describe(c) << ": " << report(run.errors));
        if (dt == 1e-3) check_physics_tolerance(run.errors);
        const Run at_support = run_case(make_case(half, 0.03, integrator, dt), references);
        const HistoryTable& a = run.result.history;
        const HistoryTable& b = at_support.result.history;
        const auto delay = static_cast<std::size_t>(std::lround(0.5 / dt));
        REQUIRE(a.n_rows() == b.n_rows() + delay);
        double worst = 0;
        for (const std::string column : {"bridge_mid_disp", "body_acc", "axle1_acc"}) {
          const std::size_t ka = a.column_index(column), kb = b.column_index(column);
          RelativeMax d;
          for (std::size_t row = 0; row < a.n_rows(); ++row)
            d.add(a(row, ka), row < delay ? 0.0 : b(row - delay, kb));
          worst = std::max(worst, d.value());
        }
        shift.push_back(worst);
        INFO("delayed-history difference " << worst);
        if (integrator == "newmark") CHECK(worst < 1e-9);
        if (integrator == "wilson") CHECK(worst < run.errors.worst_axle());
      }
      if (integrator == "wilson") {
        INFO("Wilson delayed-history difference " << shift[0] << " -> " << shift[1]);
        CHECK(std::log2(shift[0] / shift[1]) >= 1.9);
      }
    }
}
