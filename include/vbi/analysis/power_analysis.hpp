#pragma once
/// \file
/// How many crossings it takes to detect a damage: from one sample of a damage indicator on the
/// healthy bridge (`reference`, one value a crossing) and one at a damage level (`changed`), the
/// separability of the two when the indicator is averaged over n crossings, with bootstrap
/// confidence intervals, and the smallest n of a plan that reaches a target.
///
/// Definitions (A is an area under the ROC curve [-], 0.5 = indistinguishable, 1 = separated):
/// - Directional AUC: A = P(C > R) + ½ P(C = R) for one value C of `changed` and one value R of
///   `reference`, the exact Mann–Whitney statistic of the two samples.
/// - AUC of the mean of n crossings: A_n = P(mean of n values drawn with replacement from
///   `changed` > mean of n drawn from `reference`) + ½ P(tie). A_1 = A (exact). For n > 1 it is
///   estimated from `mean_draws` (M) such means a side (the rank AUC of the two sets of means),
///   with a Monte Carlo standard error of up to 0.02 at M = 400 (less as A_n nears 1).
/// - Direction: for n = 1, +1 if A >= 0.5 (the indicator rises with the change), −1 otherwise;
///   for n > 1, the sign of the difference of the two sample means, the quantity the mean of n
///   crossings converges on (it can differ from the ranks' for a skewed or two-humped indicator,
///   e.g. an identified frequency that sometimes locks onto another peak). Both are chosen from
///   the data, because which way a damage moves an indicator is not known in advance; two-sided
///   AUC = A_n in its direction. The price of not knowing the sign: for two samples of the same
///   distribution the two-sided AUC is biased above 0.5, by O(1/sqrt(sample size)) at n = 1
///   (0.8 sqrt((m + k + 1) / (12 m k)) = 0.023 for 200 a side), and more as n grows (below).
/// - Detection rate at false-alarm rate α for n crossings: the threshold is the (1 − α) quantile
///   of the reference n-means (direction −1: the α quantile); the rate is the fraction of changed
///   n-means beyond it (above; direction −1: below) [-]. n = 1 uses the samples themselves.
///   Quantiles interpolate linearly between order statistics (as vbi::percentile). For two samples
///   of the same distribution the rate exceeds α a little, from the sample quantile and the
///   direction chosen from the data: 0.062 on average for α = 0.05, n = 1, 200 a side (4000
///   simulated data sets).
/// - Confidence intervals: percentile bootstrap. Each of B replicates resamples both samples with
///   replacement (same sizes), recomputes the quantity (n-means drawn from the resamples) and the
///   interval is the (1 − c)/2 and (1 + c)/2 percentiles of the B values. The direction is held at
///   the one of the full data, so a lower bound below 0.5 says that even the sign of the change
///   is not established.
///
/// Reading the result: everything is a plug-in estimate that takes the two samples for the two
/// populations. For n large against the sample sizes, A_n is dominated by the difference of the
/// two sample means, which is partly chance: A_n -> 1 as n grows for any non-zero difference,
/// including one between two samples of the same population. The confidence interval shows this
/// (it widens with n); `crossings_needed` is from the point estimates and does not: for two
/// samples of 200 of one normal distribution and the default plan it named an n (50 or 100) in
/// 11 of 300 simulated data sets, while the 95 % interval at n = 100 reached down to 0.5 in 289.
///
/// Cost: about 2 M (sum of the n > 1 of the plan) (B + 1) random indices, 3e7 for the defaults,
/// whatever the sample sizes; the (n, replicate) pairs run on `threads` OpenMP threads.
///
/// Determinism: the result is a pure function of the finite input values (in their order) and the
/// options; the random numbers are std::mt19937_64 (its output is fixed by the standard) seeded
/// through SplitMix64 from (seed, n, replicate), with indices drawn from the raw output by a
/// bias-free method implemented here, so the numbers are the same on every standard library and
/// do not depend on the order in which n and the replicates are evaluated.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace vbi {

/// The plan and the statistical settings of analyse_power.
struct PowerAnalysisOptions {
  /// Numbers of crossings n to evaluate (each >= 1), in the order the points are returned.
  std::vector<std::size_t> crossings{1, 2, 5, 10, 20, 50, 100};
  /// Two-sided AUC a plan must reach to count as detecting the change, in (0.5, 1) [-].
  double target_auc = 0.9;
  /// False-alarm rate α of the detection rates, in (0, 1) [-].
  double false_alarm_rate = 0.05;
  /// Bootstrap replicates B of the confidence intervals (>= 1).
  std::size_t bootstrap_resamples = 200;
  /// Means of n crossings M drawn a side to estimate A_n for n > 1 (>= 1).
  std::size_t mean_draws = 400;
  /// Confidence level c of the intervals, in (0, 1) [-].
  double confidence = 0.95;
  /// Seed of every random number of the analysis.
  std::uint64_t seed = 1;
  /// OpenMP threads (0: the OpenMP default). The result does not depend on it.
  int threads = 0;
};

/// The separability of reference and changed when the indicator is averaged over n crossings.
struct PowerPoint {
  std::size_t n_crossings = 0;  ///< n
  double auc = 0;               ///< two-sided AUC of the mean of n crossings [-]
  double auc_low = 0;           ///< its confidence interval [-]
  double auc_high = 0;
  double detection_rate = 0;  ///< detection rate at options.false_alarm_rate [-]
  double detection_low = 0;   ///< its confidence interval [-]
  double detection_high = 0;
};

/// The answer of analyse_power. With fewer than 2 finite values on a side every statistic is NaN,
/// direction is 0 and crossings_needed is empty.
struct PowerAnalysis {
  std::size_t n_reference = 0;  ///< finite reference values used
  std::size_t n_changed = 0;    ///< finite changed values used
  double auc = 0;               ///< directional AUC A = P(C > R) + ½ P(C = R), n = 1, exact [-]
  double auc_two_sided = 0;     ///< max(A, 1 − A) [-]
  double auc_low = 0;           ///< bootstrap confidence interval of auc_two_sided [-]
  double auc_high = 0;
  int direction = 0;  ///< n = 1: +1 if A >= 0.5 (the indicator rises with the change), else −1
  std::vector<PowerPoint> points;  ///< one per options.crossings, in that order
  /// The smallest n of options.crossings whose point AUC reaches options.target_auc; empty if
  /// none does ("not within the plan").
  std::optional<std::size_t> crossings_needed;
};

/// The power analysis of `changed` against `reference` (one value a crossing; non-finite values
/// are failed crossings and ignored). Throws PreconditionError for options outside their ranges.
PowerAnalysis analyse_power(const std::vector<double>& reference,
                            const std::vector<double>& changed,
                            const PowerAnalysisOptions& options = {});

/// Directional AUC P(C > R) + ½ P(C = R) over all pairs of a finite `changed` value C and a finite
/// `reference` value R [-], exact, in O((m + k) log(m + k)). NaN if either side has no finite
/// value. roc_auc_decrease (detectability.hpp) is the same statistic for a fall.
double roc_auc(const std::vector<double>& reference, const std::vector<double>& changed);

}  // namespace vbi
