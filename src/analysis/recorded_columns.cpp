#include "vbi/analysis/recorded_columns.hpp"

#include "vbi/core/error.hpp"
#include "vbi/recording/crossing_probes.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {

std::vector<Probe> recorded_columns(const Scenario& scenario) {
  if (vehicle_of(scenario) == nullptr)
    throw PreconditionError("recorded_columns", "moving_force",
                            "the columns of a moving force are not listed here; give a vehicle");
  return vehicle_crossing_probes(BeamStructure(scenario.beam), vehicle_specs(scenario),
                                 scenario.sensors);
}

}  // namespace vbi
