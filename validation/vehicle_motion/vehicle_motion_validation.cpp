// A constant force crossing the seed bridge with constant acceleration or braking
// (vehicle.acceleration; docs/theory.md §0) against the modal series with the Duhamel integral
// evaluated by quadrature (validation/common/accelerating_force_series.hpp, 20 exact sine modes
// plus the quasi-static correction for the higher ones, written from the equations and sharing no
// code with include/vbi).
//   * The reference itself: with a = 0 its 20 modes equal Frýba's closed form (fryba_series.hpp)
//     on 20 modes to 1e-9 (measured 3.1e-15), and with the correction the closed form on 200 modes
//     to 1e-6 (measured 6.3e-7).
//   * FE (20 elements, Newmark average acceleration), x0 = 0, v0 = 20 m/s, a = +8 m/s² (exit at
//     0.662 s at 25.3 m/s) and a = −10 m/s² (exit at exactly 1 s at 10 m/s), 0.2 s of free
//     vibration after the exit, ζ = 3 % Rayleigh (modes 1, 2, on the exact frequencies as the
//     moving-force case): max_t |w_FE − w_ref| / max_t |w_ref| at midspan below 2e-3 at
//     Δt = 0.5 ms, and the error falls with order ≥ 1.9 from 1 ms to 0.5 ms (a time-step error).
//     Measured (a = +8 / −10): 1.78e-4 / 1.44e-4 at 1 ms, 4.48e-5 / 3.56e-5 at 0.5 ms (order 1.99 /
//     2.01; at 2 ms 6.9e-4 / 5.8e-4, at 0.25 ms 1.0e-5 / 8.9e-6).
//   * The crossing's end time solves x(t) = L for the exit.
//   * A speed profile (vehicle.speed_profile): v(x) = 25 → 18 m/s over the first half of the span
//     and 18 → 15 m/s over the second (linear in x between the rows, a kink at midspan), x0 = 0,
//     against ForcePathSeries (force_path_series.hpp, the same Duhamel quadrature, 20 modes plus
//     the correction) on a path x(t) computed independently of the code under test: RK4 of
//     dx/dt = v(x) at h = 10 µs with cubic Hermite interpolation (speed_profile_path.hpp; its
//     error ~1e-9 m). Same FE model, damping and 0.2 s of free vibration as above: the same
//     tolerance, max_t |w_FE − w_ref| / max_t |w_ref| at midspan below 2e-3 at Δt = 0.5 ms with
//     order ≥ 1.9 from 1 ms, the error being the time step's. Measured: 1.76e-4 at 1 ms,
//     4.41e-5 at 0.5 ms (order 2.00). The exit time equals the reference path's to 1e-9 s
//     (measured 1.1e-12 s) and the closed form ln(v1/v0)/g1 + ln(v2/v1)/g2 to 1e-14.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "common/accelerating_force_series.hpp"
#include "common/force_path_series.hpp"
#include "common/fryba_series.hpp"
#include "common/speed_profile_path.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/vehicle/speed_profile.hpp"

using namespace vbi;
namespace ref = vbi::reference;

namespace {

const ref::SimplySupportedBeam beam{15.0, 3.5e10 * 0.5273, 28125.0};

ref::ModalDampingRatio rayleigh_3_percent() {
  return ref::rayleigh_damping_ratio(beam, ref::rayleigh_coefficients(beam, 1, 0.03, 2, 0.03));
}

Scenario force_scenario(double acceleration, double dt) {
  Scenario s;
  s.load = MovingForceLoad{1e5};
  s.motion.speed = 20.0;
  s.motion.start = 0.0;
  s.motion.acceleration = acceleration;
  s.solver.integrator = NewmarkOptions{0.25, 0.5};
  s.solver.dt = dt;
  return s;
}

/// max_t |FE − series| / max_t |series| of the midspan deflection, through the exit + 0.2 s.
double midspan_error(double acceleration, double dt) {
  Scenario s = force_scenario(acceleration, dt);
  s.solver.end_time = crossing_end_time(s) + 0.2;
  const CrossingResult fe = simulate_crossing(s);
  std::vector<double> times = fe.history.column("t");
  const ref::AcceleratingForceSeries series(beam, 1e5, 0.0, 20.0, acceleration,
                                            rayleigh_3_percent(), 20);
  std::vector<double> w, w_tt;
  series.point_history(7.5, times, w, w_tt);
  const std::vector<double> w_fe = fe.history.column("bridge_mid_disp");
  double diff = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    diff = std::max(diff, std::abs(w_fe[k] - (-w[k])));  // the series is downward positive
    peak = std::max(peak, std::abs(w[k]));
  }
  return diff / peak;
}

const std::vector<double> profile_x{0.0, 7.5, 15.0};
const std::vector<double> profile_v{25.0, 18.0, 15.0};

/// The force with the speed profile: (FE error as midspan_error, the exit time).
std::pair<double, double> profile_midspan_error(double dt) {
  Scenario s = force_scenario(0.0, dt);
  s.motion.profile = std::make_shared<const SpeedProfile>(profile_x, profile_v);
  s.motion.speed = s.motion.profile->speed_at(0.0);
  const double exit = crossing_end_time(s);
  s.solver.end_time = exit + 0.2;
  const CrossingResult fe = simulate_crossing(s);
  std::vector<double> times = fe.history.column("t");
  const ref::SpeedProfilePath path(profile_x, profile_v, 0.0, times.back() + 0.01, 1e-5);
  const ref::ForcePathSeries series(
      beam, 1e5, [&path](double t) { return path.position(t); }, 0.0, path.time_at(beam.length),
      path.max_speed(), rayleigh_3_percent(), 20);
  std::vector<double> w, w_tt;
  series.point_history(7.5, times, w, w_tt);
  const std::vector<double> w_fe = fe.history.column("bridge_mid_disp");
  double diff = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    diff = std::max(diff, std::abs(w_fe[k] - (-w[k])));
    peak = std::max(peak, std::abs(w[k]));
  }
  return {diff / peak, exit - path.time_at(beam.length)};
}

}  // namespace

TEST_CASE("vehicle motion: a speed profile v(x) against the modal series on an RK4 path",
          "[validation]") {
  const auto [coarse, exit_error] = profile_midspan_error(1e-3);
  const double fine = profile_midspan_error(5e-4).first;
  INFO("error " << coarse << " at 1 ms, " << fine << " at 0.5 ms, order "
                                 << std::log2(coarse / fine) << ", exit time error "
                                 << exit_error << " s");
  CHECK(fine < 2e-3);
  CHECK(std::log2(coarse / fine) >= 1.9);
  CHECK(std::abs(exit_error) < 1e-9);
  // The exit in closed form: ln(18/25)/g1 + ln(15/18)/g2, g1 = −7/7.5, g2 = −3/7.5 [1/s].
  Scenario s = force_scenario(0.0, 1e-3);
  s.motion.profile = std::make_shared<const SpeedProfile>(profile_x, profile_v);
  CHECK(crossing_end_time(s) ==
        Approx(std::log(18.0 / 25.0) / (-7.0 / 7.5) + std::log(15.0 / 18.0) / (-3.0 / 7.5))
            .epsilon(1e-14));
}

TEST_CASE("vehicle motion: the accelerating-force series at a = 0 is Fryba's closed form",
          "[validation]") {
  const ref::AcceleratingForceSeries series(beam, 1e5, 0.0, 20.0, 0.0, rayleigh_3_percent(), 20);
  const ref::FrybaMovingForce fryba(beam, 1e5, 20.0, rayleigh_3_percent(), 20);
  std::vector<double> times;
  for (int k = 0; k <= 1000; ++k) times.push_back(k * 1e-3);
  std::vector<double> w, w_tt, w_corrected, unused;
  series.point_history(7.5, times, w, w_tt, false);
  series.point_history(7.5, times, w_corrected, unused);
  const ref::FrybaMovingForce fryba_200(beam, 1e5, 20.0, rayleigh_3_percent(), 200);
  double diff = 0.0, diff_corrected = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    diff = std::max(diff, std::abs(w[k] - fryba.deflection_down(7.5, times[k])));
    diff_corrected =
        std::max(diff_corrected, std::abs(w_corrected[k] - fryba_200.deflection_down(7.5, times[k])));
    peak = std::max(peak, std::abs(w[k]));
  }
  // The quadrature against the closed form, both on 20 modes; and the 20 modes with the static
  // correction against the closed form on 200 modes (its truncation error is below 1e-9).
  INFO("max difference / peak " << diff / peak << ", corrected vs 200 modes "
                                << diff_corrected / peak);
  CHECK(diff / peak < 1e-9);
  CHECK(diff_corrected / peak < 1e-6);
}

TEST_CASE("vehicle motion: accelerating and braking force against the modal series",
          "[validation]") {
  for (const double a : {8.0, -10.0}) {
    const double coarse = midspan_error(a, 1e-3), fine = midspan_error(a, 5e-4);
    INFO("a = " << a << " m/s^2: error " << coarse << " at 1 ms, " << fine << " at 0.5 ms");
    CHECK(fine < 2e-3);
    CHECK(std::log2(coarse / fine) >= 1.9);
  }
  // The exit: 15 = 20 t − 5 t² at t = 1 s exactly; 15 = 20 t + 4 t² at t = (√640 − 20)/8.
  CHECK(crossing_end_time(force_scenario(-10.0, 1e-3)) == Approx(1.0).epsilon(1e-14));
  CHECK(crossing_end_time(force_scenario(8.0, 1e-3)) ==
        Approx((std::sqrt(640.0) - 20.0) / 8.0).epsilon(1e-14));
}
