// One crossing built in code, against the installed library (examples/cpp/CMakeLists.txt): the
// seed bridge (15 m, 20 elements, ζ = 3 % on modes 1 and 2), the seed study's half car at 20 m/s
// with its front axle 100 m before the bridge, an ISO 8608 class A road (seed 1), Wilson-θ,
// Δt = 1 ms. Prints the bridge's first natural frequency and the peak midspan acceleration, one
// `name value` line each (scripts/check_package compares them with `vbi modes` and `vbi run`).
//
// The same crossing from the command line:
//   vbi run --vehicle.start=-100 --road.profile iso8608 --road.class A --road.seed 1

#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/version.hpp"

int main() {
  try {
    vbi::Scenario scenario;  // defaults: the seed bridge, Wilson θ = 1.420815, Δt = 1 ms
    scenario.load = vbi::find_vehicle_preset("half_car")->spec;
    scenario.motion.speed = 20.0;    // [m/s]
    scenario.motion.start = -100.0;  // front axle at t = 0 [m]; the bridge starts at x = 0
    vbi::Iso8608RoadSource road;
    road.iso.psd_level = vbi::iso8608_class_level('A');
    road.iso.seed = 1;
    scenario.road.source = road;

    // The bridge and the road built here (simulate_crossing(scenario) would build them itself),
    // so that the bridge's frequencies can be printed.
    const vbi::Bridge bridge(scenario.beam, scenario.damping);
    const auto [x_begin, x_end] = vbi::wheel_path(scenario, vbi::crossing_end_time(scenario));
    const auto profile = vbi::make_road_profile(scenario.road, x_begin, x_end);
    const vbi::CrossingResult result = vbi::simulate_crossing(bridge, scenario, *profile);

    const std::vector<double> t = result.history.column("t");
    const std::vector<double> acc = result.history.column("bridge_mid_acc");
    std::size_t peak = 0;
    for (std::size_t i = 1; i < acc.size(); ++i)
      if (std::abs(acc[i]) > std::abs(acc[peak])) peak = i;

    std::printf("vbi_version %s\n", vbi::version_string);
    std::printf("f1_hz %.17g\n", bridge.fundamental_frequency_hz());
    std::printf("steps %ld\n", result.n_steps);
    std::printf("peak_bridge_mid_acc_m_s2 %.17g\n", std::abs(acc[peak]));
    std::printf("peak_time_s %.17g\n", t[peak]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crossing_example: %s\n", e.what());
    return 1;
  }
}
