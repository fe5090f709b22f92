#include "vbi/analysis/mode_shapes.hpp"

#include <cmath>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

ModeShapeTable mode_shape_table(const BeamStructure& beam, const Modes& modes) {
  const int n_modes = static_cast<int>(modes.omega.size());
  if (modes.shapes.cols() != n_modes || modes.shapes.rows() != beam.n_dofs())
    throw PreconditionError("mode_shape_table", "", "the modes need their shapes");
  std::vector<std::string> columns{"x_m"};
  for (int i = 1; i <= n_modes; ++i) {
    columns.push_back("mode" + std::to_string(i) + "_disp");
    columns.push_back("mode" + std::to_string(i) + "_rot");
  }
  ModeShapeTable out;
  out.shapes = HistoryTable(columns, beam.n_nodes());
  // Scale: the largest nodal deflection of each mode becomes +1. The M-normalised vector has
  // φᵀ M φ = 1, so the scaled mode's modal mass is scale².
  std::vector<double> scale(n_modes, 0.0);
  for (int i = 0; i < n_modes; ++i) {
    double largest = 0.0;
    for (int n = 0; n < beam.n_nodes(); ++n) {
      const int dof = beam.free_dof(n, 0);
      if (dof >= 0 && std::abs(modes.shapes(dof, i)) > std::abs(largest))
        largest = modes.shapes(dof, i);
    }
    // A mode with no deflection at any node (impossible for a beam held by supports) keeps its
    // M-normalised scale.
    scale[i] = largest != 0.0 ? 1.0 / largest : 1.0;
    out.modal_mass_kg.push_back(scale[i] * scale[i]);
  }
  for (int n = 0; n < beam.n_nodes(); ++n) {
    double* row = out.shapes.append_row();
    row[0] = beam.node_positions()[n];
    for (int i = 0; i < n_modes; ++i)
      for (int k = 0; k < 2; ++k) {
        const int dof = beam.free_dof(n, k);
        row[1 + 2 * i + k] = dof >= 0 ? scale[i] * modes.shapes(dof, i) : 0.0;
      }
  }
  return out;
}

}  // namespace vbi
