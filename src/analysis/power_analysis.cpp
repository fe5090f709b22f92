#include "vbi/analysis/power_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finite_values(const std::vector<double>& x) {
  std::vector<double> out;
  out.reserve(x.size());
  for (double v : x)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

// SplitMix64's output function (Steele, Lea & Flood 2014): a bijection of 64-bit words in which
// every input bit reaches every output bit, so (seed, n, replicate) that differ in one bit still
// give unrelated engine seeds.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// One stream per (n, replicate): a result does not depend on which other n are in the plan nor on
// the order (or the thread) in which the streams are used.
std::uint64_t stream_seed(std::uint64_t seed, std::size_t n, std::size_t replicate) {
  return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(n)) ^
                    static_cast<std::uint64_t>(replicate));
}

// Uniform indices from std::mt19937_64, whose output sequence the standard fixes (unlike that of
// std::uniform_int_distribution, which is up to the library).
class IndexStream {
 public:
  explicit IndexStream(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, size), size >= 1.
  std::uint32_t below(std::uint32_t size) {
    // Lemire (2019), "Fast random integer generation in an interval": the high word of x * size
    // is uniform once the products whose low word is below 2^32 mod size are rejected; the
    // modulo is needed only when the low word is below size (rarely).
    std::uint64_t product = std::uint64_t{next32()} * size;
    auto low = static_cast<std::uint32_t>(product);
    if (low < size) {
      const auto threshold = static_cast<std::uint32_t>((std::uint64_t{1} << 32) % size);
      while (low < threshold) {
        product = std::uint64_t{next32()} * size;
        low = static_cast<std::uint32_t>(product);
      }
    }
    return static_cast<std::uint32_t>(product >> 32);
  }

 private:
  // Two 32-bit words from each 64-bit output (low half first): the engine is most of the cost of
  // the n-means, and 32 bits are plenty for sample sizes below 2^32.
  std::uint32_t next32() {
    if (has_high_) {
      has_high_ = false;
      return static_cast<std::uint32_t>(word_ >> 32);
    }
    word_ = engine_();
    has_high_ = true;
    return static_cast<std::uint32_t>(word_);
  }

  std::mt19937_64 engine_;
  std::uint64_t word_ = 0;
  bool has_high_ = false;
};

// P(c > r) + ½ P(c = r) of two ascending samples in one merge pass. Twice the Mann–Whitney U is
// an integer, so the only rounding is that of the final division.
double auc_of_sorted(const std::vector<double>& r, const std::vector<double>& c) {
  std::uint64_t twice_u = 0;
  std::size_t below = 0, not_above = 0;  // r[0, below) < v, r[0, not_above) <= v
  for (double v : c) {
    while (below < r.size() && r[below] < v) ++below;
    not_above = std::max(not_above, below);
    while (not_above < r.size() && r[not_above] <= v) ++not_above;
    twice_u += 2 * static_cast<std::uint64_t>(below) + (not_above - below);
  }
  return static_cast<double>(twice_u) /
         (2.0 * static_cast<double>(r.size()) * static_cast<double>(c.size()));
}

// Quantile q in [0, 1] of an ascending sample: the definition of vbi::percentile (linear
// interpolation between order statistics), without its copy and sort.
double quantile_of_sorted(const std::vector<double>& s, double q) {
  const double position = q * static_cast<double>(s.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (position - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

// Fraction of c above the (1 − α) quantile of r, both ascending (the samples are oriented so that
// the change is a rise).
double detection_of_sorted(const std::vector<double>& r, const std::vector<double>& c,
                           double alpha) {
  const double threshold = quantile_of_sorted(r, 1.0 - alpha);
  const auto above = c.end() - std::upper_bound(c.begin(), c.end(), threshold);
  return static_cast<double>(above) / static_cast<double>(c.size());
}

void resample(const std::vector<double>& x, IndexStream& stream, std::vector<double>& out) {
  const auto size = static_cast<std::uint32_t>(x.size());
  out.resize(x.size());
  for (double& v : out) v = x[stream.below(size)];
}

void draw_means(const std::vector<double>& x, std::size_t n, std::size_t draws, IndexStream& stream,
                std::vector<double>& out) {
  const auto size = static_cast<std::uint32_t>(x.size());
  out.resize(draws);
  for (double& mean : out) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += x[stream.below(size)];
    mean = sum / static_cast<double>(n);
  }
}

struct Estimate {
  double auc;        // A_n in the orientation of the samples
  double detection;  // detection rate at the false-alarm rate
};

struct Buffers {
  std::vector<double> r, c, r_means, c_means;
};

// The statistics of one replicate for n crossings: replicate 0 is the data itself, replicate
// b >= 1 a bootstrap resample of both sides. The draws come in a fixed order from the stream of
// (n, replicate): reference resample, changed resample, reference means, changed means.
Estimate estimate(const std::vector<double>& r, const std::vector<double>& c, std::size_t n,
                  std::size_t replicate, const PowerAnalysisOptions& options, Buffers& buffers) {
  IndexStream stream(stream_seed(options.seed, n, replicate));
  const std::vector<double>* rs = &r;
  const std::vector<double>* cs = &c;
  if (replicate > 0) {
    resample(r, stream, buffers.r);
    resample(c, stream, buffers.c);
    rs = &buffers.r;
    cs = &buffers.c;
  }
  if (n == 1) {
    buffers.r_means = *rs;
    buffers.c_means = *cs;
  } else {
    draw_means(*rs, n, options.mean_draws, stream, buffers.r_means);
    draw_means(*cs, n, options.mean_draws, stream, buffers.c_means);
  }
  std::sort(buffers.r_means.begin(), buffers.r_means.end());
  std::sort(buffers.c_means.begin(), buffers.c_means.end());
  return {auc_of_sorted(buffers.r_means, buffers.c_means),
          detection_of_sorted(buffers.r_means, buffers.c_means, options.false_alarm_rate)};
}

// The point estimates and percentile-bootstrap intervals for n crossings.
PowerPoint power_point(const std::vector<double>& r, const std::vector<double>& c, std::size_t n,
                       const PowerAnalysisOptions& options) {
  Buffers buffers;
  const Estimate point = estimate(r, c, n, 0, options, buffers);
  std::vector<double> aucs(options.bootstrap_resamples), detections(options.bootstrap_resamples);
  for (std::size_t b = 0; b < options.bootstrap_resamples; ++b) {
    const Estimate e = estimate(r, c, n, b + 1, options, buffers);
    aucs[b] = e.auc;
    detections[b] = e.detection;
  }
  const double low = 50.0 * (1.0 - options.confidence), high = 50.0 * (1.0 + options.confidence);
  PowerPoint p;
  p.n_crossings = n;
  p.auc = point.auc;
  p.auc_low = percentile(aucs, low);
  p.auc_high = percentile(aucs, high);
  p.detection_rate = point.detection;
  p.detection_low = percentile(detections, low);
  p.detection_high = percentile(detections, high);
  return p;
}

void check_options(const PowerAnalysisOptions& o) {
  const auto refuse = [](const std::string& value, const std::string& allowed) {
    throw PreconditionError("analyse_power", value, allowed);
  };
  if (o.crossings.empty()) refuse("", "options.crossings must hold at least one n");
  for (std::size_t n : o.crossings)
    if (n == 0) refuse("crossings 0", "every number of crossings must be >= 1");
  // Written as !(inside) so that NaN is refused too.
  if (!(o.target_auc > 0.5 && o.target_auc < 1.0))
    refuse("target_auc " + format_number(o.target_auc), "must be in (0.5, 1)");
  if (!(o.false_alarm_rate > 0.0 && o.false_alarm_rate < 1.0))
    refuse("false_alarm_rate " + format_number(o.false_alarm_rate), "must be in (0, 1)");
  if (!(o.confidence > 0.0 && o.confidence < 1.0))
    refuse("confidence " + format_number(o.confidence), "must be in (0, 1)");
  if (o.bootstrap_resamples == 0) refuse("bootstrap_resamples 0", "must be >= 1");
  if (o.mean_draws == 0) refuse("mean_draws 0", "must be >= 1");
}

}  // namespace

double roc_auc(const std::vector<double>& reference, const std::vector<double>& changed) {
  std::vector<double> r = finite_values(reference), c = finite_values(changed);
  if (r.empty() || c.empty()) return nan;
  std::sort(r.begin(), r.end());
  std::sort(c.begin(), c.end());
  return auc_of_sorted(r, c);
}

PowerAnalysis analyse_power(const std::vector<double>& reference,
                            const std::vector<double>& changed,
                            const PowerAnalysisOptions& options) {
  check_options(options);
  std::vector<double> r = finite_values(reference), c = finite_values(changed);
  PowerAnalysis result;
  result.n_reference = r.size();
  result.n_changed = c.size();
  if (r.size() < 2 || c.size() < 2) {
    // One value a side has no spread to resample: nothing can be said.
    result.auc = result.auc_two_sided = result.auc_low = result.auc_high = nan;
    for (std::size_t n : options.crossings)
      result.points.push_back({n, nan, nan, nan, nan, nan, nan});
    return result;
  }
  constexpr std::size_t max_size = std::numeric_limits<std::uint32_t>::max();
  if (r.size() > max_size || c.size() > max_size)
    throw PreconditionError("analyse_power", std::to_string(std::max(r.size(), c.size())),
                            "each sample must hold fewer than 2^32 values");

  result.auc = roc_auc(r, c);
  result.direction = result.auc >= 0.5 ? 1 : -1;
  // Orient the samples so that the change is a rise: negation is exact (also of sums and means),
  // so one code path serves both directions and a mirrored input gives the mirrored answer.
  if (result.direction < 0) {
    for (double& v : r) v = -v;
    for (double& v : c) v = -v;
  }

  // n = 1 gives the summary's interval; evaluated once even if the plan also holds it.
  const PowerPoint single = power_point(r, c, 1, options);
  result.auc_two_sided = single.auc;
  result.auc_low = single.auc_low;
  result.auc_high = single.auc_high;
  for (std::size_t n : options.crossings) {
    result.points.push_back(n == 1 ? single : power_point(r, c, n, options));
    const PowerPoint& p = result.points.back();
    if (p.auc >= options.target_auc && (!result.crossings_needed || n < *result.crossings_needed))
      result.crossings_needed = n;
  }
  return result;
}

}  // namespace vbi
