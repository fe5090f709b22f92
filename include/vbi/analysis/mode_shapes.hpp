#pragma once
/// \file
/// Mode shapes as a table a user can plot: deflection and rotation of every mode at every node
/// (constrained DOFs as 0), each mode scaled to a largest deflection of +1, with the modal mass
/// of that scaling (`vbi modes --shapes FILE`, `vbi.modes(..., shapes=True)`).

#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace vbi {

struct ModeShapeTable {
  /// Columns x_m, then mode<i>_disp [-] and mode<i>_rot [1/m] for every mode; one row per node.
  HistoryTable shapes{{}, 0};
  /// φᵢᵀ M φᵢ of each scaled mode [kg] (the mass of a single-DOF oscillator equivalent to mode i
  /// when its deflection is measured at the mode's largest point).
  std::vector<double> modal_mass_kg;
};

/// `modes` must hold shapes (lowest_modes(..., with_shapes = true)) of `beam`.
ModeShapeTable mode_shape_table(const BeamStructure& beam, const Modes& modes);

}  // namespace vbi
