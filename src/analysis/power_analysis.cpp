#include "vbi/analysis/power_analysis.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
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

// 32-bit words from std::mt19937_64, whose output sequence the standard fixes (unlike that of
// std::uniform_int_distribution, which is up to the library): two a 64-bit output, low half first.
class WordStream {
 public:
  explicit WordStream(std::uint64_t seed) : engine_(seed) {}

  std::uint32_t next() {
    if (has_high_) {
      has_high_ = false;
      return static_cast<std::uint32_t>(word_ >> 32);
    }
    word_ = engine_();
    has_high_ = true;
    return static_cast<std::uint32_t>(word_);
  }

 private:
  std::mt19937_64 engine_;
  std::uint64_t word_ = 0;
  bool has_high_ = false;
};

// Uniform indices in [0, size), without bias, several from one 32-bit word: the indices are the
// cost of the n-means (2 M n per n and replicate), and a 300-value sample needs 8.2 bits an index.
//
// Lemire's multiply-shift method (Lemire 2019, "Fast random integer generation in an interval";
// batched: Brackett-Rozinsky & Lemire 2024). For a word w and P = size^k, multiplying the low
// word by size k times gives digits r_1..r_k with w P = (r_1 size^(k-1) + ... + r_k) 2^32 + l:
// the digits are those of floor(w P / 2^32), which is uniform in [0, P) (so the digits are
// independent and uniform) once the words with l < 2^32 mod P are rejected.
class IndexStream {
 public:
  IndexStream(WordStream& words, std::uint32_t size) : words_(words), size_(size) {
    // k with the most indices a word on average, k (1 - (2^32 mod P) / 2^32), P = size^k <= 2^32:
    // 3 for 300 values (P = 2.7e7, 0.6 % of the words rejected), 4 for 100, 1 above 65536.
    constexpr std::uint64_t two_32 = std::uint64_t{1} << 32;
    double best_yield = 0;
    std::uint64_t range = 1;
    for (std::size_t k = 1; k <= max_batch && range * size <= two_32; ++k) {
      range *= size;
      const double yield =
          static_cast<double>(k) * (1.0 - static_cast<double>(two_32 % range) / 0x1.0p32);
      if (yield > best_yield) {
        best_yield = yield;
        batch_ = k;
        threshold_ = static_cast<std::uint32_t>(two_32 % range);
      }
    }
  }

  /// Fills out[0, count). The digits of a last, partial batch that are not needed are dropped.
  void fill(std::uint32_t* out, std::size_t count) {
    std::size_t i = 0;
    for (; i + batch_ <= count; i += batch_) decode(out + i);
    if (i < count) {
      std::uint32_t tail[max_batch];
      decode(tail);
      std::copy(tail, tail + (count - i), out + i);
    }
  }

 private:
  static constexpr std::size_t max_batch = 8;

  void decode(std::uint32_t* digits) {
    for (;;) {
      std::uint32_t low = words_.next();
      for (std::size_t i = 0; i < batch_; ++i) {
        const std::uint64_t product = std::uint64_t{low} * size_;
        digits[i] = static_cast<std::uint32_t>(product >> 32);
        low = static_cast<std::uint32_t>(product);
      }
      if (low >= threshold_) return;
    }
  }

  WordStream& words_;
  std::uint32_t size_;
  std::size_t batch_ = 1;
  std::uint32_t threshold_ = 0;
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

// The number of values of the ascending, non-empty r that are <= v, by a binary search without
// branches on the data (the compiler selects with a conditional move): the searches of the M
// changed means replace their sort.
std::size_t count_not_above(const std::vector<double>& r, double v) {
  const double* base = r.data();
  std::size_t size = r.size();
  // The count is in [base - r, base - r + size].
  while (size > 1) {
    const std::size_t half = size / 2;
    base = base[half] <= v ? base + half : base;
    size -= half;
  }
  return static_cast<std::size_t>(base - r.data()) + (*base <= v ? 1 : 0);
}

// P(c > r) + ½ P(c = r) for an ascending r and any c, by one search a value of c:
// 2 U = sum over c of (#r < c) + (#r <= c).
double auc_against_sorted(const std::vector<double>& r, const std::vector<double>& c) {
  std::uint64_t twice_u = 0;
  for (double v : c) {
    const std::size_t not_above = count_not_above(r, v);
    // Ties are rare for continuous indicators; only then is the second search needed.
    const bool tie = not_above > 0 && r[not_above - 1] == v;
    const std::size_t below =
        tie ? static_cast<std::size_t>(std::lower_bound(r.begin(), r.end(), v) - r.begin())
            : not_above;
    twice_u += static_cast<std::uint64_t>(below) + not_above;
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
  // Two statements, so that no compiler fuses them into one FMA (clang does within an expression
  // on targets that have it): the threshold is the same on every platform.
  const double step = (position - static_cast<double>(lo)) * (s[hi] - s[lo]);
  return s[lo] + step;
}

// Fraction of c above the (1 − α) quantile of the ascending r (the samples are oriented so that
// the change is a rise).
double detection_against_sorted(const std::vector<double>& r, const std::vector<double>& c,
                                double alpha) {
  const double threshold = quantile_of_sorted(r, 1.0 - alpha);
  std::size_t above = 0;
  for (double v : c) above += v > threshold ? 1 : 0;
  return static_cast<double>(above) / static_cast<double>(c.size());
}

void resample(const std::vector<double>& x, WordStream& words, std::vector<std::uint32_t>& indices,
              std::vector<double>& out) {
  IndexStream index(words, static_cast<std::uint32_t>(x.size()));
  indices.resize(x.size());
  index.fill(indices.data(), indices.size());
  out.resize(x.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = x[indices[i]];
}

// `draws` means of n values drawn with replacement from x. The sums grow one draw at a time for
// all means together: no chain of dependent additions, and each mean is still summed in the
// order of its draws.
void draw_means(const std::vector<double>& x, std::size_t n, std::size_t draws, WordStream& words,
                std::vector<std::uint32_t>& indices, std::vector<double>& out) {
  IndexStream index(words, static_cast<std::uint32_t>(x.size()));
  indices.resize(draws);
  out.assign(draws, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    index.fill(indices.data(), draws);
    for (std::size_t j = 0; j < draws; ++j) out[j] += x[indices[j]];
  }
  for (double& mean : out) mean /= static_cast<double>(n);
}

struct Estimate {
  double auc;        // A_n in the orientation of the samples
  double detection;  // detection rate at the false-alarm rate
};

struct Buffers {
  std::vector<double> r, c, r_means, c_means;
  std::vector<std::uint32_t> indices;
};

// The statistics of one replicate for n crossings: replicate 0 is the data itself, replicate
// b >= 1 a bootstrap resample of both sides. The draws come in a fixed order from the stream of
// (n, replicate): reference resample, changed resample, reference means, changed means.
Estimate estimate(const std::vector<double>& r, const std::vector<double>& c, std::size_t n,
                  std::size_t replicate, const PowerAnalysisOptions& options, Buffers& buffers) {
  WordStream words(stream_seed(options.seed, n, replicate));
  const std::vector<double>* rs = &r;
  const std::vector<double>* cs = &c;
  if (replicate > 0) {
    resample(r, words, buffers.indices, buffers.r);
    resample(c, words, buffers.indices, buffers.c);
    rs = &buffers.r;
    cs = &buffers.c;
  }
  if (n == 1) {
    buffers.r_means = *rs;
    buffers.c_means = *cs;
  } else {
    draw_means(*rs, n, options.mean_draws, words, buffers.indices, buffers.r_means);
    draw_means(*cs, n, options.mean_draws, words, buffers.indices, buffers.c_means);
  }
  std::sort(buffers.r_means.begin(), buffers.r_means.end());
  return {auc_against_sorted(buffers.r_means, buffers.c_means),
          detection_against_sorted(buffers.r_means, buffers.c_means, options.false_alarm_rate)};
}

// The estimates of every distinct n of the plan (and n = 1, for the summary) and every replicate,
// in parallel. Each (n, replicate) is a task with its own stream and its own slot, so the result
// does not depend on the number of threads nor on the schedule.
std::vector<std::vector<Estimate>> estimate_all(const std::vector<double>& r,
                                                const std::vector<double>& c,
                                                const std::vector<std::size_t>& ns,
                                                const PowerAnalysisOptions& options) {
  const std::size_t replicates = options.bootstrap_resamples + 1;
  std::vector<std::vector<Estimate>> estimates(ns.size(), std::vector<Estimate>(replicates));
  const auto tasks = static_cast<long>(ns.size() * replicates);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  // Small analyses stay on the calling thread: waking a team costs milliseconds on a busy machine.
  double draws = 0;
  for (std::size_t n : ns)
    draws += static_cast<double>(replicates) *
             static_cast<double>(r.size() + c.size() + (n > 1 ? 2 * options.mean_draws * n : 0));
  const bool parallel = threads > 1 && draws > 1e6;
  std::exception_ptr failure;  // an exception must not leave the parallel region
#pragma omp parallel num_threads(threads) if (parallel)
  {
    Buffers buffers;
#pragma omp for schedule(dynamic)
    for (long t = 0; t < tasks; ++t) {
      const auto i = static_cast<std::size_t>(t) / replicates;
      const auto b = static_cast<std::size_t>(t) % replicates;
      try {
        estimates[i][b] = estimate(r, c, ns[i], b, options, buffers);
      } catch (...) {
#pragma omp critical(vbi_power_analysis_failure)
        if (!failure) failure = std::current_exception();
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
  return estimates;
}

// The point estimates (replicate 0) and the percentile-bootstrap intervals for n crossings.
PowerPoint summarise(std::size_t n, const std::vector<Estimate>& estimates, double confidence) {
  std::vector<double> aucs, detections;
  for (std::size_t b = 1; b < estimates.size(); ++b) {
    aucs.push_back(estimates[b].auc);
    detections.push_back(estimates[b].detection);
  }
  const double low = 50.0 * (1.0 - confidence), high = 50.0 * (1.0 + confidence);
  PowerPoint p;
  p.n_crossings = n;
  p.auc = estimates[0].auc;
  p.auc_low = percentile(aucs, low);
  p.auc_high = percentile(aucs, high);
  p.detection_rate = estimates[0].detection;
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
  if (o.threads < 0) refuse("threads " + std::to_string(o.threads), "must be >= 0");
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
  // The mean over n > 1 crossings converges on the sample mean, so its direction is the sign of
  // the difference of the means, which need not be the ranks' (a skewed or two-humped
  // indicator: an identified frequency that sometimes locks onto another peak). Each n is
  // compared in the direction of its own statistic: n = 1 by the ranks, n > 1 by the means.
  const auto mean = [](const std::vector<double>& x) {
    double sum = 0;
    for (double v : x) sum += v;
    return sum / static_cast<double>(x.size());
  };
  const int mean_direction = mean(c) >= mean(r) ? 1 : -1;
  // Orient the samples so that the change is a rise: negation is exact (also of sums and means),
  // so one code path serves both directions and a mirrored input gives the mirrored answer.
  const auto oriented = [](std::vector<double> x, int direction) {
    if (direction < 0)
      for (double& v : x) v = -v;
    return x;
  };

  // Each distinct n once, n = 1 always (the summary's interval), the largest first: they take the
  // longest, and the dynamic schedule balances the rest around them.
  std::vector<std::size_t> ns = options.crossings;
  ns.push_back(1);
  std::sort(ns.begin(), ns.end(), std::greater<>());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  std::vector<std::size_t> many(ns.begin(), ns.end() - 1);  // n > 1 (ns ends with 1)
  const std::vector<std::vector<Estimate>> one =
      estimate_all(oriented(r, result.direction), oriented(c, result.direction), {1}, options);
  const std::vector<std::vector<Estimate>> more =
      many.empty()
          ? std::vector<std::vector<Estimate>>{}
          : estimate_all(oriented(r, mean_direction), oriented(c, mean_direction), many, options);
  const auto point = [&](std::size_t n) {
    if (n == 1) return summarise(1, one[0], options.confidence);
    const auto i = static_cast<std::size_t>(std::find(many.begin(), many.end(), n) - many.begin());
    return summarise(n, more[i], options.confidence);
  };

  const PowerPoint single = point(1);
  result.auc_two_sided = single.auc;
  result.auc_low = single.auc_low;
  result.auc_high = single.auc_high;
  for (std::size_t n : options.crossings) {
    result.points.push_back(point(n));
    const PowerPoint& p = result.points.back();
    if (p.auc >= options.target_auc && (!result.crossings_needed || n < *result.crossings_needed))
      result.crossings_needed = n;
  }
  return result;
}

}  // namespace vbi
