// recorded_columns lists, without building a system, the columns a crossing records: the
// reference is the crossing itself (the probes and the history columns of simulate_crossing).
#include "vbi/analysis/recorded_columns.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

namespace {

std::vector<std::string> names_of(const std::vector<Probe>& probes) {
  std::vector<std::string> names;
  for (const Probe& p : probes) names.push_back(p.name);
  return names;
}

}  // namespace

TEST_CASE("recorded_columns are the columns the crossing records, in its order",
          "[analysis][recorded_columns]") {
  Scenario s;  // the default vehicle preset on the default bridge
  s.sensors.sensors = {{"s1", 5.0}};
  s.sensors.under_wheels = true;
  TrafficMember second;
  second.motion.start = -30.0;
  s.traffic.push_back(second);

  const std::vector<Probe> listed = recorded_columns(s);
  const CrossingResult run = simulate_crossing(s);
  CHECK(names_of(listed) == names_of(run.probes));
  REQUIRE(listed.size() == run.history.n_columns());
  for (std::size_t i = 0; i < listed.size(); ++i) CHECK(listed[i].unit == run.probes[i].unit);
  // What the study's noise check relies on: the sensor's and the second vehicle's columns.
  const std::vector<std::string> names = names_of(listed);
  CHECK(names.front() == "t");
  CHECK(std::count(names.begin(), names.end(), "s1_acc") == 1);
  CHECK(std::count(names.begin(), names.end(), "v2_x_front") == 1);
}

TEST_CASE("recorded_columns refuses a moving force", "[analysis][recorded_columns]") {
  Scenario s;
  s.load = MovingForceLoad{};
  CHECK_THROWS_AS(recorded_columns(s), PreconditionError);
}
