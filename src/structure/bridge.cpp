#include "vbi/structure/bridge.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace vbi {
namespace {

std::vector<double> frequencies_for(const BeamStructure& beam, const RayleighSpec& damping) {
  const int needed = std::max({damping.mode_i, damping.mode_j, 6});
  const int count = static_cast<int>(std::min<Index>(needed, beam.n_dofs()));
  if (std::max(damping.mode_i, damping.mode_j) > count)
    throw SpecError("bridge.damping_modes",
                    std::to_string(damping.mode_i) + "," + std::to_string(damping.mode_j),
                    "the mesh has only " + std::to_string(beam.n_dofs()) + " modes");
  return lowest_modes(beam, count, false).omega;
}

}  // namespace

Bridge::Bridge(const BeamSpec& beam, const RayleighSpec& damping)
    : Bridge(std::make_shared<const BeamStructure>(beam), damping, {}) {}

Bridge::Bridge(std::shared_ptr<const BeamStructure> beam, const RayleighSpec& damping,
               std::vector<double> omega)
    : beam_(std::move(beam)), damping_spec_(damping), omega_(std::move(omega)) {
  validate(damping_spec_);
  if (omega_.empty()) omega_ = frequencies_for(*beam_, damping_spec_);
  const double wi = omega_[damping_spec_.mode_i - 1], wj = omega_[damping_spec_.mode_j - 1];
  if (!(std::abs(wj - wi) > 1e-9 * wj))
    throw SpecError(
        "bridge.damping_modes",
        std::to_string(damping_spec_.mode_i) + "," + std::to_string(damping_spec_.mode_j),
        "the two modes have equal frequencies; choose modes with distinct frequencies");
  const double zeta = damping_spec_.damping_ratio;
  rayleigh_ = rayleigh_coefficients(wi, wj, zeta, zeta);
}

SparseMatrix Bridge::damping() const {
  return rayleigh_damping_matrix(rayleigh_, beam_->mass(), beam_->stiffness());
}

Bridge Bridge::with_damping_ratio(double damping_ratio) const {
  RayleighSpec spec = damping_spec_;
  spec.damping_ratio = damping_ratio;
  return Bridge(beam_, spec, omega_);
}

double Bridge::fundamental_frequency_hz() const { return omega_.front() / (2.0 * M_PI); }

}  // namespace vbi
