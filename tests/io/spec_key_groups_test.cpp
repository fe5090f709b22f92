// Each module's keys, declared beside its spec, set that spec's own fields: a list declared
// from one module alone reads text and numbers straight into a BeamSpec, SolverKeys, RoadKeys
// or SensorLayout, and refuses a bad value naming the key.
#include <catch2/catch.hpp>
#include <variant>

#include "../support/input_error.hpp"
#include "vbi/recording/sensor_keys.hpp"
#include "vbi/road/road_keys.hpp"
#include "vbi/structure/beam_keys.hpp"
#include "vbi/time/solver_keys.hpp"
#include "vbi/vehicle/vehicle_keys.hpp"

using namespace vbi;
using vbi::test::input_error_message;

TEST_CASE("spec keys: the beam's keys set BeamSpec and RayleighSpec themselves",
          "[io][parameters]") {
  BeamSpec beam;
  RayleighSpec damping;
  ParameterList list;
  declare_beam_keys(list, beam, damping);
  list.set("bridge.spans", "12,18");
  list.set("bridge.damage", "5:7:0.5");
  list.set_number("bridge.damping_ratio", 0.03);
  list.set_number("bridge.youngs_modulus", 3.5e10);
  CHECK(beam.span_lengths == std::vector<double>{12.0, 18.0});
  REQUIRE(beam.damage.size() == 1);
  CHECK(beam.damage[0].x_begin == 5.0);
  CHECK(beam.damage[0].x_end == 7.0);
  CHECK(beam.damage[0].stiffness_factor == 0.5);
  CHECK(damping.damping_ratio == 0.03);
  CHECK(beam.youngs_modulus == 3.5e10);
  CHECK(input_error_message([&] {
          list.set_number("bridge.damping_ratio", 1.0);
        }).find("bridge.damping_ratio") != std::string::npos);
  // Only the beam's keys: the table and preset are io's, the vehicle's its own module's.
  CHECK_FALSE(list.is_declared("bridge.preset"));
  CHECK_FALSE(list.is_declared("vehicle.speed"));
}

TEST_CASE("spec keys: the solver's keys make the SolverSpec of the integrator chosen",
          "[io][parameters]") {
  SolverKeys keys;
  ParameterList list;
  declare_solver_keys(list, keys);
  list.set("solver.newmark_beta", "0.3");  // before the integrator that uses it is named
  list.set("solver.integrator", "newmark");
  list.set("solver.end", "2.5");
  const SolverSpec spec = to_solver_spec(keys);
  REQUIRE(std::holds_alternative<NewmarkOptions>(spec.integrator));
  CHECK(std::get<NewmarkOptions>(spec.integrator).beta == 0.3);
  CHECK(spec.end_time == 2.5);
  list.set("solver.integrator", "wilson");
  list.set_number("solver.theta", 1.5);
  const SolverSpec wilson = to_solver_spec(keys);
  REQUIRE(std::holds_alternative<WilsonOptions>(wilson.integrator));
  CHECK(std::get<WilsonOptions>(wilson.integrator).theta == 1.5);
  CHECK(input_error_message([&] { list.set_number("solver.theta", 1.0); }).find("solver.theta") !=
        std::string::npos);
}

TEST_CASE("spec keys: the road's keys make its RoadSpec, the class its level", "[io][parameters]") {
  RoadKeys keys;
  ParameterList list;
  declare_road_keys(list, keys);
  CHECK(std::holds_alternative<SmoothRoadSource>(to_road_spec(keys).source));
  list.set("road.profile", "iso8608");
  list.set("road.class", "B");
  const RoadSpec b = to_road_spec(keys);
  REQUIRE(std::holds_alternative<Iso8608RoadSource>(b.source));
  CHECK(std::get<Iso8608RoadSource>(b.source).iso.psd_level == iso8608_class_level('B'));
  list.set_number("road.psd_level", 7e-6);  // overrides the class
  CHECK(std::get<Iso8608RoadSource>(to_road_spec(keys).source).iso.psd_level == 7e-6);
  list.set("road.profile", "file");
  CHECK(input_error_message([&] { (void)to_road_spec(keys); }).find("road.file") !=
        std::string::npos);
}

TEST_CASE("spec keys: the sensor keys set SensorLayout's typed quantities", "[io][parameters]") {
  SensorLayout layout;
  ParameterList list;
  declare_sensor_keys(list, layout);
  list.set("output.sensors", "mid:7.5,12");
  list.set("output.sensor_quantities", "acc,disp,acc");  // each once, in the order given
  list.set("output.vehicle_dofs", "all");
  REQUIRE(layout.sensors.size() == 2);
  CHECK(layout.sensors[0].name == "mid");
  CHECK(layout.sensors[1].name == "sensor2");
  CHECK(layout.quantities ==
        std::vector<SensorQuantity>{SensorQuantity::acc, SensorQuantity::disp});
  CHECK(layout.all_vehicle_dofs);
  const std::string bad =
      input_error_message([&] { list.set("output.sensor_quantities", "jerk"); });
  CHECK(bad.find("output.sensor_quantities") != std::string::npos);
  CHECK(bad.find("strain") != std::string::npos);  // the valid ones listed
}

TEST_CASE("spec keys: a further vehicle's keys are its own", "[io][parameters]") {
  FurtherVehicleKeys v;
  ParameterList list;
  declare_further_vehicle_keys(list, v, "3");
  list.set("vehicle.3.model", "quarter_car");
  list.set_number("vehicle.3.gravity", 9.0);
  list.set_number("vehicle.3.speed", 12.5);
  CHECK(v.model == "quarter_car");
  CHECK(v.changes.gravity == 9.0);
  CHECK(v.speed == 12.5);
  CHECK_FALSE(list.is_declared("vehicle.2.speed"));
}
