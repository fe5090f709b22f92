// The columns of a crossing (recording/crossing_probes.hpp): every vehicle's, prefixed for the
// further ones, and each further force's position.
#include "vbi/recording/crossing_probes.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

TEST_CASE("traffic columns: vehicle 1's names unchanged, v<k>_ for the others", "[recording]") {
  const BeamStructure beam(BeamSpec{});
  const VehicleSpec half = find_vehicle_preset("half_car")->spec;
  const VehicleSpec quarter = find_vehicle_preset("quarter_car")->spec;
  SensorLayout layout;
  layout.under_wheels = true;
  const std::vector<Probe> one = vehicle_crossing_probes(beam, half, layout);
  const std::vector<Probe> two = vehicle_crossing_probes(beam, {half, quarter}, layout);
  const std::vector<std::string> names = probe_names(two);
  const auto index = [&](const std::string& name) {
    return std::find(names.begin(), names.end(), name) - names.begin();
  };
  // Vehicle 1's columns, in the same order, then vehicle 2's, then the deck under every wheel.
  for (std::size_t i = 0; i < one.size(); ++i)
    if (one[i].name.rfind("deck_under", 0) != 0) CHECK(names[i] == one[i].name);
  for (const char* name : {"v2_x_front", "v2_body_disp", "v2_body_acc", "v2_axle1_disp",
                           "v2_axle1_acc", "v2_contact1_force", "v2_road1", "deck_under3_disp"})
    CHECK(index(name) < static_cast<long>(names.size()));
  CHECK(index("v2_body_pitch_acc") == static_cast<long>(names.size()));  // a quarter car
  const Probe& axle = two[static_cast<std::size_t>(index("v2_axle1_acc"))];
  CHECK(axle.vehicle == 1);
  CHECK(axle.axle == 2);  // global wheel 3
  CHECK(axle.dof == Vehicle(half).n_dofs() + 1);
  CHECK(axle.window.axle == 2);
}

TEST_CASE("moving-force columns: v<k>_x_front for each further force", "[recording]") {
  const BeamStructure beam(BeamSpec{});
  const std::vector<std::string> names = probe_names(moving_force_probes(beam, 2));
  CHECK(std::find(names.begin(), names.end(), "x_front") != names.end());
  CHECK(std::find(names.begin(), names.end(), "v2_x_front") != names.end());
  CHECK(std::find(names.begin(), names.end(), "v3_x_front") == names.end());
}
