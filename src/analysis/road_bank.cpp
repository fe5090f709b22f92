#include "vbi/analysis/road_bank.hpp"

#include <algorithm>

namespace vbi {
namespace {

/// The spectrum a generator draws from: everything but the seed and the coverage.
bool same_spectrum(const Iso8608Spec& a, const Iso8608Spec& b) {
  return a.psd_level == b.psd_level && a.waviness == b.waviness && a.n_min == b.n_min &&
         a.n_max == b.n_max && a.dx == b.dx;
}

}  // namespace

Iso8608Generator& RoadBank::generator(const Iso8608Spec& source) {
  for (const auto& g : generators_)
    if (same_spectrum(g->spec(), source)) return *g;
  Iso8608Spec over_coverage = source;
  over_coverage.x_begin = x_begin_;
  over_coverage.x_end = x_end_;
  generators_.push_back(std::make_unique<Iso8608Generator>(over_coverage));
  return *generators_.back();
}

const SampledProfile& RoadBank::road(const Iso8608Spec& source, unsigned long seed,
                                     double footprint, const std::vector<RoadFeature>& features) {
  Iso8608Generator& g = generator(source);
  const auto hit = std::find_if(kept_.begin(), kept_.end(), [&](const Kept& k) {
    return k.generator == &g && k.seed == seed && k.footprint == footprint &&
           k.features == features;
  });
  if (hit != kept_.end()) return *hit->profile;
  SampledProfile profile = g.generate(seed);
  if (footprint > 0) profile = moving_average(profile, footprint);
  if (!features.empty()) profile = with_features(profile, features, footprint);
  auto made = std::make_unique<const SampledProfile>(std::move(profile));
  if (kept_.size() == capacity) kept_.erase(kept_.begin());
  kept_.push_back({&g, seed, footprint, features, std::move(made)});
  return *kept_.back().profile;
}

}  // namespace vbi
