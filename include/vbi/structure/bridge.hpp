#pragma once
/// \file
/// The bridge as the integrators see it: the assembled beam plus its Rayleigh damping matrix.

#include <memory>
#include <vector>

#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/rayleigh_damping.hpp"

namespace vbi {

class Bridge {
 public:
  /// Assembles the beam, finds the modes needed for the Rayleigh fit, forms C.
  Bridge(const BeamSpec& beam, const RayleighSpec& damping);

  /// The same beam (shared, not re-assembled) with another damping ratio on the same two modes:
  /// what an ensemble over damping levels needs.
  Bridge with_damping_ratio(double damping_ratio) const;

  const BeamStructure& beam() const { return *beam_; }
  /// The beam, shared: what an object that reads its matrices after the bridge is gone holds.
  const std::shared_ptr<const BeamStructure>& shared_beam() const { return beam_; }
  Index n_dofs() const { return beam_->n_dofs(); }
  /// M and K assembled as sparse matrices on each call (BeamStructure::mass); the bands are
  /// beam().mass_band() and beam().stiffness_band().
  SparseMatrix mass() const { return beam_->mass(); }
  SparseMatrix stiffness() const { return beam_->stiffness(); }
  /// C = αM + βK, formed on each call: nothing in the time loop needs C itself (BridgeSolver
  /// works with M and K and the two coefficients), so a bridge does not hold a third matrix.
  SparseMatrix damping() const;
  const RayleighSpec& damping_spec() const { return damping_spec_; }
  const RayleighCoefficients& rayleigh() const { return rayleigh_; }
  /// The lowest few circular frequencies ω [rad/s] (at least up to the damping modes).
  const std::vector<double>& circular_frequencies() const { return omega_; }
  double fundamental_frequency_hz() const;  ///< f_1 [Hz]

 private:
  Bridge(std::shared_ptr<const BeamStructure> beam, const RayleighSpec& damping,
         std::vector<double> omega);
  std::shared_ptr<const BeamStructure> beam_;
  RayleighSpec damping_spec_;
  std::vector<double> omega_;
  RayleighCoefficients rayleigh_;
};

}  // namespace vbi
