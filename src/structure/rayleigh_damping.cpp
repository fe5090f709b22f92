#include "vbi/structure/rayleigh_damping.hpp"

#include <cmath>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

void validate(const RayleighSpec& spec) {
  // Single values (0 <= zeta < 1, modes >= 1) are checked where the keys are read; this is the
  // invariant between them (and the precondition the fit needs).
  const std::string modes = std::to_string(spec.mode_i) + "," + std::to_string(spec.mode_j);
  if (spec.mode_i < 1 || spec.mode_j < 1)
    throw SpecError("bridge.damping_modes", modes, "mode numbers start at 1");
  if (spec.mode_i == spec.mode_j)
    throw SpecError("bridge.damping_modes", modes, "needs two different modes");
}

RayleighCoefficients rayleigh_coefficients(double omega_i, double omega_j, double zeta_i,
                                           double zeta_j) {
  const double factor = 2.0 * omega_i * omega_j / (omega_j * omega_j - omega_i * omega_i);
  return {factor * (omega_j * zeta_i - omega_i * zeta_j),
          factor * (-zeta_i / omega_j + zeta_j / omega_i)};
}

double rayleigh_damping_ratio(const RayleighCoefficients& c, double omega) {
  return c.alpha / (2.0 * omega) + c.beta * omega / 2.0;
}

SparseMatrix rayleigh_damping_matrix(const RayleighCoefficients& c, const SparseMatrix& mass,
                                     const SparseMatrix& stiffness) {
  SparseMatrix damping = c.alpha * mass + c.beta * stiffness;
  damping.makeCompressed();
  return damping;
}

}  // namespace vbi
