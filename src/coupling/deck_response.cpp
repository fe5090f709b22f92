#include "vbi/coupling/deck_response.hpp"

namespace vbi {

DeckResponse::DeckResponse(const BeamStructure& beam, const std::vector<Probe>& probes)
    : beam_(beam), static_needed_(needs_static_state(probes)) {
  int n_wheels = 0;
  for (const Probe& p : probes)
    if (p.axle >= 0) n_wheels = std::max(n_wheels, p.axle + 1);
  positions_.assign(std::max(n_wheels, 1), -1.0);
  if (!static_needed_) return;
  // Once per crossing: the deck's stiffness is constant (supports and springs are in K).
  stiffness_factor_ = std::make_unique<CholmodFactor>();
  stiffness_factor_->analyze(beam_.stiffness());
  stiffness_factor_->factorize(beam_.stiffness());
  load_ = Vector::Zero(beam_.n_dofs());
  static_state_ = Vector::Zero(beam_.n_dofs());
}

void DeckResponse::update(const double* positions, const double* loads, int n_loads) {
  for (int i = 0; i < n_loads && i < static_cast<int>(positions_.size()); ++i)
    positions_[i] = positions[i];
  if (!static_needed_) return;
  load_.setZero();
  bool loaded = false;
  for (int i = 0; i < n_loads; ++i) {
    const BeamLocation loc = beam_.locate(positions[i]);
    if (!loc.on_beam) continue;
    loc.scatter(-loads[i], load_);  // downward loads on upward-positive DOFs
    loaded = true;
  }
  if (loaded)
    stiffness_factor_->solve(load_.data(), static_state_.data(), 1);
  else
    static_state_.setZero();
}

double DeckResponse::value(const Probe& p, ConstVectorRef u) const {
  const auto on_deck = [&](double x) { return x >= 0.0 && x <= beam_.length(); };
  switch (p.quantity) {
    case ProbeQuantity::static_section:
      return p.section.apply(static_state_);
    case ProbeQuantity::wheel_deflection:
      return beam_.locate(positions_[p.axle]).interpolate(u);
    case ProbeQuantity::wheel_static_deflection:
      return beam_.locate(positions_[p.axle]).interpolate(static_state_);
    case ProbeQuantity::wheel_moment:
      return on_deck(positions_[p.axle])
                 ? beam_.section(positions_[p.axle], SectionQuantity::moment).apply(u)
                 : 0.0;
    case ProbeQuantity::wheel_static_moment:
      return on_deck(positions_[p.axle])
                 ? beam_.section(positions_[p.axle], SectionQuantity::moment).apply(static_state_)
                 : 0.0;
    default:
      return 0.0;
  }
}

}  // namespace vbi
