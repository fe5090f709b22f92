#include "vbi/analysis/power_analysis.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/random.hpp"

using namespace vbi;

namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Normal samples by Box–Muller from the raw mt19937_64 output (std::normal_distribution is up to
// the library), so the test data are the same everywhere.
std::vector<double> normal_sample(std::size_t size, double mean, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&engine] {  // in (0, 1]
    return (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53;
  };
  std::vector<double> x(size);
  const double two_pi = 2.0 * std::acos(-1.0);
  for (double& v : x)
    v = mean + std::sqrt(-2.0 * std::log(uniform())) * std::cos(two_pi * uniform());
  return x;
}

double brute_force_auc(const std::vector<double>& reference, const std::vector<double>& changed) {
  double wins = 0;
  for (double r : reference)
    for (double c : changed) wins += c > r ? 1.0 : (c == r ? 0.5 : 0.0);
  return wins / (static_cast<double>(reference.size()) * static_cast<double>(changed.size()));
}

// The detection rate of one crossing computed apart: the direction from the pair count, the
// threshold by vbi::percentile, the changed values beyond it counted.
double detection_rate_apart(const std::vector<double>& reference,
                            const std::vector<double>& changed, double alpha) {
  const bool rises = brute_force_auc(reference, changed) >= 0.5;
  const double threshold = percentile(reference, 100 * (rises ? 1 - alpha : alpha));
  double beyond = 0;
  for (double v : changed) beyond += rises ? v > threshold : v < threshold;
  return beyond / static_cast<double>(changed.size());
}

const PowerPoint& point_at(const PowerAnalysis& a, std::size_t n) {
  for (const PowerPoint& p : a.points)
    if (p.n_crossings == n) return p;
  FAIL("no point for n = " << n);
  return a.points.front();
}

bool same_bits(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool identical(const PowerAnalysis& a, const PowerAnalysis& b) {
  if (a.n_reference != b.n_reference || a.n_changed != b.n_changed || a.direction != b.direction ||
      a.crossings_needed != b.crossings_needed || a.points.size() != b.points.size())
    return false;
  if (!same_bits(a.auc, b.auc) || !same_bits(a.auc_two_sided, b.auc_two_sided) ||
      !same_bits(a.auc_low, b.auc_low) || !same_bits(a.auc_high, b.auc_high))
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const PowerPoint &p = a.points[i], &q = b.points[i];
    if (p.n_crossings != q.n_crossings || !same_bits(p.auc, q.auc) ||
        !same_bits(p.auc_low, q.auc_low) || !same_bits(p.auc_high, q.auc_high) ||
        !same_bits(p.detection_rate, q.detection_rate) ||
        !same_bits(p.detection_low, q.detection_low) ||
        !same_bits(p.detection_high, q.detection_high))
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("roc_auc: equals the brute-force pair count exactly, ties included", "[power]") {
  std::mt19937_64 engine(11);
  for (std::size_t m : {1, 2, 7, 50, 301}) {
    for (std::size_t k : {1, 3, 64, 250}) {
      std::vector<double> continuous_r(m), continuous_c(k), tied_r(m), tied_c(k);
      for (std::size_t i = 0; i < m; ++i) {
        continuous_r[i] = static_cast<double>(engine() >> 11) * 0x1.0p-53;
        tied_r[i] = static_cast<double>(engine() % 6);  // many ties, within and across samples
      }
      for (std::size_t i = 0; i < k; ++i) {
        continuous_c[i] = static_cast<double>(engine() >> 11) * 0x1.0p-53 + 0.1;
        tied_c[i] = static_cast<double>(engine() % 6 + 1);
      }
      CAPTURE(m, k);
      CHECK(roc_auc(continuous_r, continuous_c) == brute_force_auc(continuous_r, continuous_c));
      CHECK(roc_auc(tied_r, tied_c) == brute_force_auc(tied_r, tied_c));
      CHECK(roc_auc(tied_c, tied_r) == brute_force_auc(tied_c, tied_r));
    }
  }
  // 1 2 3 4 against 3 4 5 6: 16 pairs, changed above in 13, two ties -> (13 + 1) / 16.
  CHECK(roc_auc({1, 2, 3, 4}, {3, 4, 5, 6}) == 14.0 / 16.0);
  CHECK(roc_auc({2, 2}, {2, 2, 2}) == 0.5);
  // The same statistic as roc_auc_decrease, for a rise.
  CHECK(roc_auc({1, 5, 2, 8}, {3, 3, 9}) ==
        Approx(1.0 - roc_auc_decrease({1, 5, 2, 8}, {3, 3, 9})));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(roc_auc({1, nan, 2}, {nan, 3}) == 1.0);
  CHECK(std::isnan(roc_auc({}, {1.0})));
  CHECK(std::isnan(roc_auc({1.0}, {nan})));
}

TEST_CASE("power analysis: for two normal samples the AUC of n crossings is Phi(delta sqrt(n/2))",
          "[power]") {
  // N(0, 1) against N(delta, 1): the mean of n crossings is N(0, 1/n) against N(delta, 1/n), so
  // A_n = Phi(delta sqrt(n) / sqrt(2)). Samples of 20000 and 10000 means a side keep the sampling
  // error of A_5 near 0.007 (4000 and 400 would give 0.02, too close to the tolerance).
  const double delta = 0.3;
  const std::vector<double> reference = normal_sample(20000, 0.0, 1);
  const std::vector<double> changed = normal_sample(20000, delta, 2);
  PowerAnalysisOptions options;
  options.mean_draws = 10000;
  options.bootstrap_resamples = 20;  // the intervals are tested elsewhere
  const PowerAnalysis a = analyse_power(reference, changed, options);

  CHECK(a.n_reference == 20000);
  CHECK(a.direction == 1);
  CHECK(a.auc == Approx(normal_cdf(delta / std::sqrt(2.0))).margin(0.02));
  CHECK(a.auc_two_sided == a.auc);
  CHECK(point_at(a, 1).auc == a.auc);
  CHECK(point_at(a, 5).auc == Approx(normal_cdf(delta * std::sqrt(5.0 / 2.0))).margin(0.03));
  for (const PowerPoint& p : a.points) {
    CAPTURE(p.n_crossings);
    CHECK(p.auc == Approx(normal_cdf(delta * std::sqrt(p.n_crossings / 2.0))).margin(0.03));
    // Detection at α for a shift of the mean by delta with sd 1/sqrt(n): 1 - Phi(z_α - delta √n).
    CHECK(p.detection_rate ==
          Approx(1.0 - normal_cdf(1.6448536269514722 - delta * std::sqrt(double(p.n_crossings))))
              .margin(0.03));
  }

  // The smallest n of the plan whose true A_n reaches the target; the design keeps it away from
  // the target on both sides so that the test is not decided by the sampling error.
  std::optional<std::size_t> expected;
  for (std::size_t n : options.crossings) {
    const double truth = normal_cdf(delta * std::sqrt(n / 2.0));
    REQUIRE(std::abs(truth - options.target_auc) > 0.03);
    if (truth >= options.target_auc && !expected) expected = n;
  }
  REQUIRE(expected == std::size_t{50});
  CHECK(a.crossings_needed == expected);

  // Not within the plan: the same change with at most 20 crossings.
  options.crossings = {1, 2, 5, 10, 20};
  CHECK_FALSE(analyse_power(reference, changed, options).crossings_needed);
}

TEST_CASE("power analysis: two samples of one distribution, AUC near 0.5, false alarms near alpha",
          "[power]") {
  const std::size_t size = 200;
  const std::vector<double> reference = normal_sample(size, 0, 3),
                            changed = normal_sample(size, 0, 4);
  PowerAnalysisOptions options;
  options.crossings = {1, 5};
  const PowerAnalysis a = analyse_power(reference, changed, options);
  CHECK(a.auc == Approx(0.5).margin(0.1));  // 3.5 standard errors (0.029)
  CHECK(a.auc_two_sided >= 0.5);            // the direction is chosen from the data
  CHECK(a.auc_low < 0.5);                   // and the interval says it is not established
  const double alpha = options.false_alarm_rate;
  CHECK(point_at(a, 1).detection_rate == detection_rate_apart(reference, changed, alpha));
  // The rate of one data set: binomial over the changed sample plus the spread of the reference
  // quantile, each sqrt(α(1 − α)/200).
  const double sigma = std::sqrt(alpha * (1 - alpha) * (2.0 / size));
  CHECK(point_at(a, 1).detection_rate == Approx(alpha).margin(4 * sigma));

  // Averaged over 50 data sets, n = 1: α plus the known excess (header: 0.062 over 4000 data
  // sets, from the sample quantile and the direction chosen from the data), within 4 standard
  // errors of the mean (0.023 / sqrt(50)).
  options.crossings = {1};
  options.bootstrap_resamples = 10;
  const int sets = 50;
  double sum = 0;
  for (int s = 0; s < sets; ++s) {
    const std::vector<double> r = normal_sample(size, 0, 100 + 2 * s),
                              c = normal_sample(size, 0, 101 + 2 * s);
    const double rate = analyse_power(r, c, options).points.front().detection_rate;
    CHECK(rate == detection_rate_apart(r, c, alpha));
    sum += rate;
  }
  CHECK(sum / sets == Approx(0.062).margin(4 * 0.023 / std::sqrt(double(sets))));
}

TEST_CASE(
    "power analysis: the bootstrap interval covers the true AUC and narrows with the sample size",
    "[power]") {
  const double delta = 1.0;
  const double truth_1 = normal_cdf(delta / std::sqrt(2.0));
  const double truth_5 = normal_cdf(delta * std::sqrt(5.0 / 2.0));
  PowerAnalysisOptions options;
  options.crossings = {1, 5};

  const PowerAnalysis small =
      analyse_power(normal_sample(100, 0, 5), normal_sample(100, delta, 6), options);
  const PowerAnalysis large =
      analyse_power(normal_sample(1600, 0, 7), normal_sample(1600, delta, 8), options);
  for (const PowerAnalysis* a : {&small, &large}) {
    CAPTURE(a->n_reference);
    CHECK(a->auc_low < a->auc_two_sided);
    CHECK(a->auc_two_sided < a->auc_high);
    CHECK(a->auc_low < truth_1);
    CHECK(truth_1 < a->auc_high);
    const PowerPoint& p5 = point_at(*a, 5);
    CHECK(p5.auc_low < truth_5);
    CHECK(truth_5 < p5.auc_high);
    CHECK(p5.detection_low <= p5.detection_rate);
    CHECK(p5.detection_rate <= p5.detection_high);
  }
  // 16 times the sample, a quarter of the width (up to the bootstrap's own noise).
  const double ratio = (large.auc_high - large.auc_low) / (small.auc_high - small.auc_low);
  CHECK(ratio == Approx(0.25).margin(0.1));

  // Coverage over 40 data sets of 100 a side: 38 expected for 95 %, binomial sd 1.4.
  int covered_1 = 0, covered_5 = 0;
  const int sets = 40;
  for (int s = 0; s < sets; ++s) {
    const PowerAnalysis a = analyse_power(normal_sample(100, 0, 1000 + 2 * s),
                                          normal_sample(100, delta, 1001 + 2 * s), options);
    covered_1 += a.auc_low <= truth_1 && truth_1 <= a.auc_high;
    covered_5 += point_at(a, 5).auc_low <= truth_5 && truth_5 <= point_at(a, 5).auc_high;
  }
  CHECK(covered_1 >= 33);
  CHECK(covered_5 >= 33);
}

TEST_CASE("power analysis: same seed, same bits, another seed, other intervals", "[power]") {
  const std::vector<double> reference = normal_sample(150, 0, 9),
                            changed = normal_sample(120, 0.5, 10);
  PowerAnalysisOptions options;
  const PowerAnalysis a = analyse_power(reference, changed, options);
  CHECK(identical(a, analyse_power(reference, changed, options)));
  options.seed = 2;
  const PowerAnalysis b = analyse_power(reference, changed, options);
  CHECK(b.auc == a.auc);  // n = 1 is exact: no random number in it
  CHECK(point_at(b, 1).auc == point_at(a, 1).auc);
  CHECK(b.auc_low != a.auc_low);
  CHECK(b.auc_high != a.auc_high);
  CHECK(point_at(b, 10).auc != point_at(a, 10).auc);
  CHECK(point_at(b, 10).auc_low != point_at(a, 10).auc_low);
}

TEST_CASE("power analysis: the result does not depend on the number of threads", "[power]") {
  const std::vector<double> reference = normal_sample(150, 0, 18),
                            changed = normal_sample(120, 0.3, 19);
  PowerAnalysisOptions options;
  options.threads = 1;
  const PowerAnalysis one = analyse_power(reference, changed, options);
  for (int threads : {2, 3, 8}) {
    CAPTURE(threads);
    options.threads = threads;
    CHECK(identical(one, analyse_power(reference, changed, options)));
  }
}

TEST_CASE("power analysis: a point does not depend on the rest of the plan (a stream per n)",
          "[power]") {
  const std::vector<double> reference = normal_sample(80, 0, 12),
                            changed = normal_sample(90, 0.4, 13);
  PowerAnalysisOptions options;
  options.crossings = {20, 5, 1, 2};
  const PowerAnalysis full = analyse_power(reference, changed, options);
  options.crossings = {5};
  const PowerAnalysis alone = analyse_power(reference, changed, options);
  CHECK(full.points[1].n_crossings == 5);
  CHECK(same_bits(full.points[1].auc, alone.points[0].auc));
  CHECK(same_bits(full.points[1].auc_low, alone.points[0].auc_low));
  CHECK(same_bits(full.points[1].detection_high, alone.points[0].detection_high));
  // The summary's n = 1 interval is there with or without n = 1 in the plan.
  CHECK(same_bits(full.auc_low, alone.auc_low));
  CHECK(same_bits(full.points[2].auc_high, alone.auc_high));
}

TEST_CASE("power analysis: a falling indicator, the mirrored input gives the mirrored answer",
          "[power]") {
  const std::vector<double> reference = normal_sample(150, 0, 14),
                            changed = normal_sample(150, 0.6, 15);
  std::vector<double> reference_down = reference, changed_down = changed;
  for (double& v : reference_down) v = -v;
  for (double& v : changed_down) v = -v;
  const PowerAnalysis up = analyse_power(reference, changed);
  const PowerAnalysis down = analyse_power(reference_down, changed_down);
  CHECK(up.direction == 1);
  CHECK(down.direction == -1);
  CHECK(down.auc == Approx(1.0 - up.auc).margin(1e-15));
  CHECK(up.auc_two_sided == up.auc);
  CHECK(down.auc_two_sided == Approx(std::max(down.auc, 1 - down.auc)).margin(1e-15));
  // Negation is exact, so after the orientation both see the same numbers.
  PowerAnalysis down_as_up = down;
  down_as_up.auc = up.auc;
  down_as_up.direction = 1;
  CHECK(identical(down_as_up, up));
  CHECK(up.points.back().detection_rate > 0.9);  // 100 crossings see a 0.6 sd shift
  CHECK(point_at(down, 1).detection_rate ==
        detection_rate_apart(reference_down, changed_down, 0.05));
}

TEST_CASE("power analysis: failed crossings (NaN, inf) are ignored", "[power]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> reference = normal_sample(60, 0, 16),
                            changed = normal_sample(70, 0.5, 17);
  std::vector<double> reference_failed, changed_failed{nan};
  for (std::size_t i = 0; i < reference.size(); ++i) {
    reference_failed.push_back(reference[i]);
    if (i % 7 == 0) reference_failed.push_back(nan);
  }
  for (std::size_t i = 0; i < changed.size(); ++i)
    changed_failed.insert(changed_failed.end(), {changed[i], i % 2 == 0 ? inf : -inf});
  changed_failed.push_back(nan);
  PowerAnalysisOptions options;
  options.crossings = {1, 10};
  const PowerAnalysis clean = analyse_power(reference, changed, options);
  const PowerAnalysis failed = analyse_power(reference_failed, changed_failed, options);
  CHECK(failed.n_reference == 60);
  CHECK(failed.n_changed == 70);
  CHECK(identical(clean, failed));
}

TEST_CASE("power analysis: fewer than two finite values a side give NaN and no crossings needed",
          "[power]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PowerAnalysisOptions options;
  options.crossings = {1, 5};
  for (const auto& [reference, changed] :
       std::vector<std::pair<std::vector<double>, std::vector<double>>>{
           {{}, {1, 2, 3}}, {{1.0, nan}, {1, 2, 3}}, {{1, 2, 3}, {nan, nan, 4.0}}}) {
    const PowerAnalysis a = analyse_power(reference, changed, options);
    CHECK(std::isnan(a.auc));
    CHECK(std::isnan(a.auc_two_sided));
    CHECK(std::isnan(a.auc_low));
    CHECK(std::isnan(a.auc_high));
    CHECK(a.direction == 0);
    CHECK_FALSE(a.crossings_needed);
    REQUIRE(a.points.size() == 2);
    CHECK(a.points[1].n_crossings == 5);
    CHECK(std::isnan(a.points[1].auc));
    CHECK(std::isnan(a.points[1].detection_rate));
  }
  // Two a side is enough.
  CHECK(analyse_power({1, 2}, {3, 4}, options).auc == 1.0);
}

TEST_CASE("power analysis: options outside their ranges are refused with PreconditionError",
          "[power]") {
  const std::vector<double> reference{1, 2, 3}, changed{2, 3, 4};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto refused = [&](auto change) {
    PowerAnalysisOptions options;
    change(options);
    try {
      analyse_power(reference, changed, options);
    } catch (const PreconditionError&) {
      return true;
    }
    return false;
  };
  CHECK(refused([](PowerAnalysisOptions& o) { o.crossings.clear(); }));
  CHECK(refused([](PowerAnalysisOptions& o) { o.crossings = {1, 0, 5}; }));
  for (double target : {0.5, 1.0, 0.3, nan}) {
    CAPTURE(target);
    CHECK(refused([target](PowerAnalysisOptions& o) { o.target_auc = target; }));
  }
  for (double alpha : {0.0, 1.0, -0.1, nan}) {
    CAPTURE(alpha);
    CHECK(refused([alpha](PowerAnalysisOptions& o) { o.false_alarm_rate = alpha; }));
  }
  for (double confidence : {0.0, 1.0, 95.0, nan}) {
    CAPTURE(confidence);
    CHECK(refused([confidence](PowerAnalysisOptions& o) { o.confidence = confidence; }));
  }
  CHECK(refused([](PowerAnalysisOptions& o) { o.bootstrap_resamples = 0; }));
  CHECK(refused([](PowerAnalysisOptions& o) { o.mean_draws = 0; }));
  CHECK(refused([](PowerAnalysisOptions& o) { o.threads = -1; }));
  // Options are checked even when the data say nothing.
  PowerAnalysisOptions bad;
  bad.mean_draws = 0;
  CHECK_THROWS_AS(analyse_power({}, {}, bad), PreconditionError);
  CHECK_FALSE(refused([](PowerAnalysisOptions&) {}));
}

TEST_CASE("power analysis: n > 1 is compared in the direction of the means", "[analysis][power]") {
  // The changed sample rises in rank (90 % of it shifted up by 0.5) but its mean falls (10 % of
  // it at -10, an indicator that sometimes locks onto another value): one crossing sees the rise,
  // the mean of many sees the fall, and both count as detected change.
  vbi::NormalSource normal(11);
  std::vector<double> reference(400), changed(400);
  for (double& v : reference) v = normal();
  for (std::size_t i = 0; i < changed.size(); ++i)
    changed[i] = i % 10 == 0 ? -10.0 : 0.5 + normal();
  vbi::PowerAnalysisOptions o;
  o.crossings = {1, 50};
  o.bootstrap_resamples = 20;
  const vbi::PowerAnalysis a = vbi::analyse_power(reference, changed, o);
  CHECK(a.direction == 1);
  CHECK(a.auc > 0.55);
  // Means of 50: reference ~ N(0, 0.14), changed ~ mean -0.55, sd ~0.44: separated downward.
  CHECK(a.points[1].auc > 0.85);
  CHECK(a.points[1].auc_low >= 0.5);
}
