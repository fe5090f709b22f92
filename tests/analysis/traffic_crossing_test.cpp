// Traffic from the keys to the history: a convoy's positions and end time, the defaults of the
// traffic.* keys, the refusals (one line naming the key), vehicle 1 alone unchanged, and
// traffic.count / traffic.headway as study axes and draws (identical for 1 and 2 threads).
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>

#include "../support/input_error.hpp"
#include "../support/study_runs.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/time/time_loop.hpp"

using namespace vbi;

namespace {

using Keys = std::vector<std::pair<std::string, std::string>>;

Config config_of(const Keys& keys) {
  Config c;
  for (const auto& [k, v] : keys) c.set(k, v);
  return c;
}

Scenario scenario_of(const Keys& keys) { return read_scenario(config_of(keys)); }

}  // namespace

TEST_CASE("convoy: every front axle at start + v t, the end when the last leaves", "[traffic]") {
  // Three half cars (5.5 m) at 20 m/s, 20 m apart front to front, vehicle 1 at -5 m.
  const Scenario s = scenario_of({{"vehicle.start", "-5"},
                                  {"solver.integrator", "newmark"},
                                  {"traffic.count", "2"},
                                  {"traffic.headway", "20"}});
  REQUIRE(s.traffic.size() == 2);
  CHECK(s.traffic[0].motion.start == -25.0);
  CHECK(s.traffic[1].motion.start == -45.0);
  CHECK(s.traffic[1].motion.speed == 20.0);
  // The last axle of vehicle 3 leaves when its front axle is at 15 + 5.5 m.
  const double end = (15.0 + 5.5 + 45.0) / 20.0;
  CHECK(crossing_end_time(s) == Approx(end).epsilon(1e-14));
  CHECK(first_entry_time(s) == Approx(5.0 / 20.0).epsilon(1e-14));
  const CrossingResult r = simulate_crossing(s);
  CHECK(r.n_steps == step_count(end, s.solver.dt));
  CHECK(r.static_axle_loads.size() == 6);
  const auto x1 = r.history.column("x_front");
  const auto x2 = r.history.column("v2_x_front");
  const auto x3 = r.history.column("v3_x_front");
  const auto t = r.history.column("t");
  REQUIRE(t.size() == static_cast<std::size_t>(r.n_steps + 1));
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    worst = std::max({worst, std::abs(x1[i] - (-5.0 + 20.0 * t[i])),
                      std::abs(x2[i] - (-25.0 + 20.0 * t[i])),
                      std::abs(x3[i] - (-45.0 + 20.0 * t[i]))});
    CHECK(x1[i] - x2[i] == Approx(20.0).epsilon(1e-12));
  }
  CHECK(worst <= 1e-12);
  CHECK(t.back() >= end - 1e-12);
  CHECK(t.back() - end < s.solver.dt);
  // The approach lasted until vehicle 1's front axle could reach the bridge.
  const double lead = integrator_traits(s.solver.integrator).evaluation_lead;
  CHECK(r.n_approach_steps == static_cast<long>(std::floor(0.25 / s.solver.dt - lead)));
}

TEST_CASE("traffic keys: lists, defaults and the backward start", "[traffic]") {
  // One value for every vehicle, a list for each; count keeps the first ones.
  const Scenario s = scenario_of({{"vehicle.start", "-10"},
                                  {"traffic.models", "quarter_car,half_car,half_car"},
                                  {"traffic.speeds", "25"},
                                  {"traffic.starts", "40,-30,-60"},
                                  {"traffic.directions", "backward,forward,forward"},
                                  {"traffic.count", "2"}});
  REQUIRE(s.traffic.size() == 2);
  CHECK(std::get<VehicleSpec>(s.traffic[0].load).axles.size() == 1);
  CHECK(s.traffic[0].motion.direction == Direction::backward);
  CHECK(s.traffic[0].motion.start == 40.0);
  CHECK(s.traffic[1].motion.speed == 25.0);
  CHECK(s.traffic[1].motion.start == -30.0);
  // Backward without starts: the mirror of vehicle 1's start, then a headway apart.
  const Scenario m = scenario_of({{"vehicle.start", "-10"},
                                  {"traffic.directions", "backward,backward"},
                                  {"traffic.headway", "12"}});
  REQUIRE(m.traffic.size() == 2);
  CHECK(m.traffic[0].motion.start == 25.0);
  CHECK(m.traffic[1].motion.start == 37.0);
  // A model equal to vehicle.model is vehicle 1's vehicle with its vehicle.* changes.
  const Scenario same = scenario_of(
      {{"vehicle.body_mass", "20000"}, {"traffic.count", "1"}, {"traffic.headway", "30"}});
  CHECK(std::get<VehicleSpec>(same.traffic[0].load).body_mass == 20000.0);
  // Moving forces: traffic.forces, default vehicle.force.
  const Scenario f = scenario_of({{"vehicle.model", "moving_force"},
                                  {"traffic.forces", "6e4,7e4"},
                                  {"traffic.starts", "15,20"},
                                  {"traffic.directions", "backward"}});
  REQUIRE(f.traffic.size() == 2);
  CHECK(std::get<MovingForceLoad>(f.traffic[1].load).force == 7e4);
  // No traffic key, or a count of 0: vehicle 1 alone.
  CHECK(scenario_of({}).traffic.empty());
  CHECK(scenario_of({{"traffic.starts", "-20"}, {"traffic.count", "0"}}).traffic.empty());
}

TEST_CASE("traffic: bad input names the key", "[traffic]") {
  const std::pair<Keys, const char*> cases[] = {
      {{{"traffic.speeds", "20,25"}, {"traffic.starts", "-20,-40,-60"}}, "traffic.speeds"},
      {{{"traffic.directions", "sideways"}, {"traffic.starts", "40"}}, "traffic.directions"},
      {{{"traffic.models", "moving_force"}, {"traffic.starts", "-20"}}, "traffic.models"},
      {{{"vehicle.model", "moving_force"}, {"traffic.models", "half_car"}, {"traffic.starts", "-5"}},
       "traffic.models"},
      {{{"traffic.count", "-1"}}, "traffic.count"},
      {{{"traffic.count", "3"}, {"traffic.starts", "-20,-40"}}, "traffic.count"},
      {{{"traffic.models", "half_car"}}, "traffic.headway"},
      {{{"traffic.count", "1"}, {"traffic.headway", "2"}}, "traffic.headway"},
      {{{"traffic.forces", "1e5"}, {"traffic.starts", "-20"}}, "traffic.forces"},
      {{{"vehicle.model", "moving_force"}, {"traffic.starts", "5"}}, "traffic.starts"},
      {{{"traffic.starts", "-20"}, {"traffic.models", "multi_axle"}}, "traffic.models"},
      {{{"traffic.starts", "-6"}, {"traffic.directions", "backward"}}, "traffic.starts"},
      {{{"traffic.starts", "-20"}, {"traffic.speeds", "0"}}, "traffic.speeds"},
      {{{"traffic.starts", "-20"}, {"traffic.start_times", "-1"}}, "traffic.start_times"},
      {{{"traffic.starts", "-20"}, {"traffic.accelerations", "-20"}}, "traffic.accelerations"},
  };
  for (const auto& [keys, key] : cases) {
    INFO(key);
    CHECK(test::input_error_key([&] {
            const Scenario s = scenario_of(keys);
            crossing_end_time(s);
          }) == key);
  }
}

TEST_CASE("traffic.count = 0 is vehicle 1 alone, bit for bit", "[traffic]") {
  const Keys base{{"road.profile", "iso8608"}, {"vehicle.start", "-3"}, {"solver.end", "0.6"}};
  Keys none = base;
  none.push_back({"traffic.count", "0"});
  none.push_back({"traffic.starts", "-30"});
  const CrossingResult a = simulate_crossing(scenario_of(base));
  const CrossingResult b = simulate_crossing(scenario_of(none));
  REQUIRE(a.history.n_rows() == b.history.n_rows());
  for (const std::string& name : a.history.columns())
    CHECK(a.history.column(name) == b.history.column(name));
}

TEST_CASE("study: traffic.count as an axis, traffic.headway and traffic.count as draws",
          "[traffic][study]") {
  const Config c = config_of({{"road.profile", "iso8608"},
                              {"vehicle.start", "-5"},
                              {"vehicle.model", "quarter_car"},
                              {"study.condition", "bridge.damping_ratio"},
                              {"study.levels", "0.01 | 0.03"},
                              {"study.replicates", "2"},
                              {"study.axis.traffic.count", "0 | 1"},
                              {"traffic.headway", "30"},  // each cell's value; drawn per sample
                              {"study.draw.traffic.headway", "uniform(20, 40)"},
                              {"study.signals", "axle1_acc,bridge_mid_acc"},
                              {"study.noise.acc", "0.01"}});
  const StudyInput in = read_study(c);
  REQUIRE(in.cells.size() == 4);
  CHECK(in.cells[0].traffic.empty());
  CHECK(in.cells[2].traffic.size() == 1);
  const Study study = make_study(in);
  const std::vector<SampleResult> one = vbi::test::run_all(study, 1),
                                  two = vbi::test::run_all(study, 2);
  REQUIRE(one.size() == 8);
  for (std::size_t i = 0; i < one.size(); ++i) {
    INFO("sample " << i << ": " << one[i].message);
    CHECK(one[i].status == SampleStatus::ok);
    CHECK(one[i].indicators == two[i].indicators);
    CHECK(one[i].draws == two[i].draws);
    CHECK((one[i].draws[0] >= 20 && one[i].draws[0] <= 40));
  }
  // A second vehicle on the bridge changes the bridge's response (same road, same level).
  CHECK(one[0].indicators != one[4].indicators);

  // traffic.headway as an axis, and a list key as one axis value per entry.
  const StudyInput axes = read_study(config_of({{"vehicle.start", "-5"},
                                                {"study.condition", "bridge.damping_ratio"},
                                                {"study.levels", "0.01 | 0.03"},
                                                {"traffic.count", "1"},
                                                {"study.replicates", "1"},  // a smooth road
                                                {"study.axis.traffic.headway", "20 | 40"},
                                                {"study.axis.traffic.speeds", "20 | 25"}}));
  REQUIRE(axes.cells.size() == 8);
  std::vector<double> starts, speeds;
  for (const Scenario& cell : axes.cells) {
    REQUIRE(cell.traffic.size() == 1);
    starts.push_back(cell.traffic[0].motion.start);
    speeds.push_back(cell.traffic[0].motion.speed);
  }
  CHECK(std::count(starts.begin(), starts.end(), -25.0) == 4);
  CHECK(std::count(starts.begin(), starts.end(), -45.0) == 4);
  CHECK(std::count(speeds.begin(), speeds.end(), 25.0) == 4);

  // traffic.count drawn: uniform(0, 2) is 0 or 1 (the integer part), recorded as drawn. The cells
  // carry the largest count, so that the study's road covers every drawn vehicle.
  const Config d = config_of({{"road.profile", "iso8608"},
                              {"vehicle.start", "-5"},
                              {"vehicle.model", "quarter_car"},
                              {"study.condition", "bridge.damping_ratio"},
                              {"study.levels", "0.01 | 0.03"},
                              {"study.replicates", "6"},
                              {"traffic.headway", "30"},
                              {"traffic.count", "1"},
                              {"study.draw.traffic.count", "uniform(0, 2)"},
                              {"study.signals", "axle1_acc"}});
  const Study drawn = make_study(read_study(d));
  const std::vector<SampleResult> r1 = vbi::test::run_all(drawn, 1),
                                  r2 = vbi::test::run_all(drawn, 2);
  bool zero = false, present = false;
  for (std::size_t i = 0; i < r1.size(); ++i) {
    INFO("sample " << i << ": " << r1[i].message);
    CHECK(r1[i].status == SampleStatus::ok);
    CHECK((r1[i].draws[0] == 0.0 || r1[i].draws[0] == 1.0));
    zero = zero || r1[i].draws[0] == 0.0;
    present = present || r1[i].draws[0] == 1.0;
    CHECK(r1[i].indicators == r2[i].indicators);
  }
  CHECK(zero);
  CHECK(present);
}
