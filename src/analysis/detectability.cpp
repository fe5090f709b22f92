#include "vbi/analysis/detectability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vbi {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finite(const std::vector<double>& x) {
  std::vector<double> out;
  for (double v : x)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}
}  // namespace

double roc_auc_decrease(const std::vector<double>& reference, const std::vector<double>& changed) {
  const std::vector<double> a = finite(reference), b = finite(changed);
  if (a.empty() || b.empty()) return nan;
  // O(n m) is fine for the ensemble sizes here (a few hundred roads per level).
  double wins = 0;
  for (double x : a)
    for (double y : b) wins += x > y ? 1.0 : (x == y ? 0.5 : 0.0);
  return wins / (static_cast<double>(a.size()) * static_cast<double>(b.size()));
}

double paired_fraction_decrease(const std::vector<double>& reference,
                                const std::vector<double>& changed) {
  const std::size_t n = std::min(reference.size(), changed.size());
  double count = 0, valid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(reference[i]) || !std::isfinite(changed[i])) continue;
    ++valid;
    if (changed[i] < reference[i]) ++count;
  }
  return valid > 0 ? count / valid : nan;
}

double effect_size_log(const std::vector<double>& reference, const std::vector<double>& changed) {
  const auto logs = [](const std::vector<double>& x) {
    std::vector<double> out;
    for (double v : x)
      if (std::isfinite(v) && v > 0) out.push_back(std::log10(v));
    return out;
  };
  const std::vector<double> a = logs(reference), b = logs(changed);
  if (a.size() < 2 || b.size() < 2) return nan;
  const auto mean = [](const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
  };
  const double ma = mean(a), mb = mean(b);
  double ss = 0;
  for (double v : a) ss += (v - ma) * (v - ma);
  for (double v : b) ss += (v - mb) * (v - mb);
  const double pooled = std::sqrt(ss / static_cast<double>(a.size() + b.size() - 2));
  if (pooled == 0.0)
    return ma == mb ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), ma - mb);
  return (ma - mb) / pooled;
}

double percentile(std::vector<double> values, double p) {
  values = finite(values);
  if (values.empty()) return nan;
  std::sort(values.begin(), values.end());
  return percentile_of_sorted(values, p);
}

void percentiles_by_selection(std::vector<double>& values, const std::vector<double>& ps,
                              double* out) {
  std::size_t start = 0;  // values[0, start) are <= values[start, size) after each selection
  for (std::size_t k = 0; k < ps.size(); ++k) {
    if (values.empty()) {
      out[k] = nan;
      continue;
    }
    // The order statistics lo and lo + 1 of the definition in percentile_of_sorted.
    const double position = ps[k] / 100.0 * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(position));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    const auto first = values.begin() + static_cast<long>(start);
    std::nth_element(first, values.begin() + static_cast<long>(lo), values.end());
    const double low = values[lo];
    const double high =
        hi > lo ? *std::min_element(values.begin() + static_cast<long>(hi), values.end()) : low;
    out[k] = low + (position - static_cast<double>(lo)) * (high - low);
    start = lo;
  }
}

double percentile_of_sorted(const std::vector<double>& values, double p) {
  if (values.empty()) return nan;
  const double position = p / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (position - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace vbi
