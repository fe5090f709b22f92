// docs/theory.md §8.7: on a rigid road, with two identical axles that the body does not couple
// (a body so heavy it does not move) and r = 0 behind the front axle's start, the time-shifted
// difference D(t) = a_rear(t + s/v) − a_front(t) vanishes to round-off: a test of the delay
// bookkeeping (rear axle position, road lookup, time shift).
#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/analysis/crossing.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/signal/axle_difference.hpp"

using namespace vbi;

TEST_CASE("axle difference vanishes on a rigid road with identical uncoupled axles", "[analysis]") {
  // Class A profile on a 0.01 m grid, zero for x < x0 (where the front axle starts). x0 is off
  // the grid so that no wheel sits exactly on a sample, where the slope (tyre damping) jumps.
  const double x0 = -200.0037;
  Iso8608Spec iso;
  iso.x_begin = -210.0;
  iso.x_end = -80.0;
  iso.seed = 5;
  const SampledProfile rough = make_iso8608_profile(iso);
  std::vector<double> elevations = rough.elevations();
  for (std::size_t i = 0; i < elevations.size(); ++i)
    if (rough.x_begin() + i * rough.dx() < x0 + rough.dx()) elevations[i] = 0.0;
  const SampledProfile road(rough.x_begin(), rough.dx(), elevations);
  Scenario s;
  VehicleSpec vehicle = find_vehicle_preset("half_car")->spec;
  vehicle.body_mass = 1e12;  // the body does not move: the axles are independent oscillators
  vehicle.body_pitch_inertia = 1e13;
  vehicle.axles = {{2.75, 700, 4e5, 1e4, 1.75e6, 300}, {-2.75, 700, 4e5, 1e4, 1.75e6, 300}};
  s.load = vehicle;
  s.motion = {20.0, x0};
  s.solver.integrator = NewmarkOptions{};
  s.solver.end_time =
      4.0;  // front axle at -120 m: never on the bridge, which stays rigid (at rest)
  const Bridge bridge(s.beam, s.damping);
  const CrossingResult r = simulate_crossing(bridge, s, road);
  const auto front = r.history.column("axle1_acc");
  const auto rear = r.history.column("axle2_acc");
  const double delay = 5.5 / 20.0;  // 275 steps exactly
  const std::size_t n = front.size() - 276;
  const auto d = time_shifted_difference(front, rear, 1e-3, delay, 0, n);
  double max_a = 0, max_d = 0;
  for (std::size_t i = 0; i < n; ++i)
    max_a = std::max(max_a, std::abs(front[i])), max_d = std::max(max_d, std::abs(d[i]));
  INFO("max |a_front| " << max_a << ", max |D| " << max_d);
  CHECK(max_a > 0.1);                       // the road does excite the axles
  CHECK(max_d <= 1e-9 * max_a);             // and the difference is round-off
  CHECK(r.counters.n_factorizations == 0);  // the bridge was never needed
}
