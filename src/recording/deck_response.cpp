#include "vbi/recording/deck_response.hpp"

#include <algorithm>

namespace vbi {

DeckResponse::DeckResponse(const BeamStructure& beam, const std::vector<Probe>& probes, int n_loads)
    : beam_(beam), static_needed_(needs_static_state(probes)) {
  for (const Probe& p : probes) {
    needs_loads_ = needs_loads_ || p.quantity == ProbeQuantity::section_force ||
                   p.quantity == ProbeQuantity::wheel_moment;
    active_ = active_ || p.quantity == ProbeQuantity::section_force ||
              p.quantity == ProbeQuantity::static_section ||
              p.quantity == ProbeQuantity::wheel_deflection ||
              p.quantity == ProbeQuantity::wheel_moment ||
              p.quantity == ProbeQuantity::wheel_static_deflection ||
              p.quantity == ProbeQuantity::wheel_static_moment;
  }
  const std::size_t n = static_cast<std::size_t>(std::max(n_loads, 1));
  positions_.assign(n, -1.0);
  static_loads_.assign(n, 0.0);
  loads_.assign(n, 0.0);
  load_points_.assign(n, SectionPoint{});
  if (!static_needed_) return;
  // Once per crossing: the deck's stiffness is constant (supports and springs are in K).
  stiffness_factor_ = std::make_unique<CholmodFactor>();
  stiffness_factor_->analyze(beam_.stiffness());
  stiffness_factor_->factorize(beam_.stiffness());
  load_ = Vector::Zero(beam_.n_dofs());
  static_state_ = Vector::Zero(beam_.n_dofs());
}

void DeckResponse::update(const double* positions, const double* static_loads, const double* loads,
                          int n_loads) {
  if (!active_) return;
  n_loads = std::min<int>(n_loads, static_cast<int>(positions_.size()));
  for (int i = 0; i < n_loads; ++i) {
    positions_[i] = positions[i];
    static_loads_[i] = static_loads[i];
    loads_[i] = loads[i];
    const bool on = positions[i] >= 0.0 && positions[i] <= beam_.length();
    load_points_[i] = on ? beam_.section_point(positions[i]) : SectionPoint{};
  }
  for (std::size_t i = n_loads; i < positions_.size(); ++i) load_points_[i] = SectionPoint{};
  if (!static_needed_) return;
  load_.setZero();
  bool loaded = false;
  for (int i = 0; i < n_loads; ++i) {
    const BeamLocation loc = beam_.locate(positions[i]);
    if (!loc.on_beam) continue;
    loc.scatter(-static_loads[i], load_);  // downward loads on upward-positive DOFs
    loaded = true;
  }
  if (loaded)
    stiffness_factor_->solve(load_.data(), static_state_.data(), 1);
  else
    static_state_.setZero();
}

double DeckResponse::load_part(const SectionPoint& point, bool shear, const double* loads) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < load_points_.size(); ++i) {
    const SectionPoint& at = load_points_[i];
    // A load at an element's end node is carried by the node (its clamped-element part is 0).
    if (at.element != point.element || at.s <= 0.0 || at.s >= at.length) continue;
    sum += shear ? clamped_point_load_shear(loads[i], at.s, point.s, point.length)
                 : clamped_point_load_moment(loads[i], at.s, point.s, point.length);
  }
  return sum;
}

double DeckResponse::value(const Probe& p, ConstVectorRef u) const {
  const auto wheel_moment = [&](int i, const auto& state, const double* loads) {
    const SectionPoint& at = load_points_[i];
    if (at.element < 0) return 0.0;  // off the deck
    // The wheel was located in update(): no second search.
    const BeamFunctional f = beam_.section(at, SectionQuantity::moment);
    return f.apply(state) + load_part(at, false, loads);
  };
  switch (p.quantity) {
    case ProbeQuantity::section_force:
      return p.section.apply(u) +
             p.load_part_scale * load_part(p.point, p.shear_like, loads_.data());
    case ProbeQuantity::static_section:
      return p.section.apply(static_state_) +
             p.load_part_scale * load_part(p.point, p.shear_like, static_loads_.data());
    case ProbeQuantity::wheel_deflection:
      return beam_.locate(positions_[p.axle]).interpolate(u);
    case ProbeQuantity::wheel_static_deflection:
      return beam_.locate(positions_[p.axle]).interpolate(static_state_);
    case ProbeQuantity::wheel_moment:
      return wheel_moment(p.axle, u, loads_.data());
    case ProbeQuantity::wheel_static_moment:
      return wheel_moment(p.axle, static_state_, static_loads_.data());
    default:
      return 0.0;
  }
}

}  // namespace vbi
