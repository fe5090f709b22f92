#include "commands.hpp"

#include <cmath>
#include <iostream>

#include "vbi/analysis/mode_shapes.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_limits.hpp"
#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace vbi::app {

int run_command(const CommandLine& cl) {
  if (cl.command == "modes") return modes_command(cl);
  if (cl.command == "run") return run_crossing_command(cl);
  if (cl.command == "study") return study_command(cl);
  if (cl.command == "merge") return merge_command(cl);
  throw InputError("command", cl.command, "must be one of run, study, merge, modes");
}

int modes_command(const CommandLine& cl) {
  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  // Every key is read and checked like for a run, though the modes are undamped.
  const Scenario scenario = with_key_locations(config, [&] { return read_scenario(config); });
  check_run_fits(cl.limits, scenario, 1.0, 0.0);  // the mesh alone
  const BeamStructure beam(scenario.beam);
  if (cl.count > beam.n_dofs())
    throw InputError(
        "--count", std::to_string(cl.count),
        "the mesh has " + std::to_string(beam.n_dofs()) + " DOFs; ask for at most that many modes");
  const bool shapes = !cl.shapes_file.empty();
  const Modes modes = lowest_modes(beam, cl.count, shapes);
  if (!shapes) {
    std::cout << "mode,frequency_hz\n";
    for (std::size_t i = 0; i < modes.omega.size(); ++i)
      std::cout << i + 1 << "," << format_number(modes.omega[i] / (2 * M_PI)) << "\n";
    return 0;
  }
  const ModeShapeTable table = mode_shape_table(beam, modes);
  OutputFiles files;
  files.add_csv(cl.shapes_file, table.shapes);
  files.commit();
  std::cout << "mode,frequency_hz,modal_mass_kg\n";
  for (std::size_t i = 0; i < modes.omega.size(); ++i)
    std::cout << i + 1 << "," << format_number(modes.omega[i] / (2 * M_PI)) << ","
              << format_number(table.modal_mass_kg[i]) << "\n";
  return 0;
}

}  // namespace vbi::app
