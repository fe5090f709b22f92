#pragma once
/// \file
/// How many crossings it takes to detect a damage, as a statement with a controlled error rate
/// (docs/theory.md §9). Input: one value of a damage indicator a crossing, on the reference
/// (healthy) bridge and at a changed condition; in a study the two are paired, value i of both on
/// replicate i (the same road).
///
/// Model. The mean of an indicator over n independent crossings is, by the central limit
/// theorem, close to normal with the indicator's mean μ and variance σ²/n. The separability of the
/// n-crossing means of the changed and the reference bridge is then
///   AUC_n = P(changed n-mean beyond the reference n-mean, in the direction of the change)
///         = Φ(√n δ),   δ = |μ_C − μ_R| / √(σ_R² + σ_C²)   (the standardised change [-]).
/// For two normal populations of one σ and separation d = Δμ/σ: AUC_n = Φ(d √n / √2). AUC_n is
/// two-sided by construction: in [0.5, 1] whichever way the indicator moves.
///
/// Estimate. Δ̂ = mean of the paired differences C_i − R_i (unpaired: difference of the means),
/// S² = s_R² + s_C², δ̂ = Δ̂ / S; its standard error from the delta method over the pairs'
/// influence values (Δ̂ and S² together, so that the uncertainty of the spread counts too), and a
/// two-sided (1 − α) interval δ̂ ± t SE with Student's t on p − 1 degrees of freedom (Welch's
/// degrees of freedom unpaired). Under "no change" it is the paired (Welch) t-test of Δ = 0.
///
/// Decision, at level α = `false_detection`:
/// - the direction of the change is established when the t interval of Δ excludes 0 (the paired
///   or Welch t-test of "no change" at level α);
/// - n crossings are *supported* by the data when n ≤ n_sup = (Φ⁻¹(target) / (t SE))²: beyond,
///   the interval of the probit of AUC_n is wider than the distance from chance to the target, so
///   an AUC_n at the target could not be told from chance. For two independent samples of p
///   values and one σ, SE ≈ 1/√p and n_sup ≈ p (Φ⁻¹(target)/t)²: 0.43 p for target 0.9 and
///   α = 0.05 — a statement at n crossings needs about 2.3 n replicates (fewer when the pairs are
///   correlated through their shared road);
/// - a number is stated only for a change resolved that well: (Φ⁻¹(target)/δ_low)² <= n_sup,
///   i.e. δ_low >= t SE, so that the stated n is at most 4 times the point estimate's
///   (Φ⁻¹(target)/δ̂)²; δ_low is the bound of |δ| nearest zero;
/// - crossings needed = the smallest n of the plan whose lower confidence bound Φ(√n δ_low)
///   reaches the target.
/// P(stating an n that is not enough) ≤ α/2 for any true change (the interval misses δ from
/// above), and in a null study (δ = 0) P(stating any n) ≤ α. validation/statistics measures both.
///
/// One crossing without the model: `auc_rank` = P(C > R) + ½ P(C = R), the exact Mann–Whitney
/// statistic over all pairs (directional: < 0.5 when the indicator falls), with DeLong's interval
/// (paired: with the covariance of the two placement values of a replicate).
///
/// Detection rate at false-alarm rate a for n crossings, in the model: the threshold is the
/// (1 − a) quantile of the reference n-mean, μ_R + z_{1−a} σ_R/√n on the side of the change; the
/// rate is Φ((√n |Δ| − z_{1−a} σ_R) / σ_C), its interval from that of Δ (σ held).
///
/// Cost: O(p log p) (the ranks), no random numbers: the result is a function of the values.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vbi {

/// The plan and the statistical settings of analyse_power.
struct PowerAnalysisOptions {
  /// Numbers of crossings n to evaluate (each >= 1), in the order the points are returned.
  std::vector<std::size_t> crossings{1, 2, 5, 10, 20, 50, 100};
  /// AUC_n a number of crossings must reach (its lower confidence bound must), in (0.5, 1) [-].
  double target_auc = 0.9;
  /// α: the error rate of a statement, in (0, 0.5]; the intervals are at confidence 1 − α [-].
  double false_detection = 0.05;
  /// False-alarm rate a of the detection rates, in (0, 1) [-].
  double false_alarm_rate = 0.05;
  /// Value i of both samples is of replicate i (the same road): the samples must be of one size,
  /// and the pairs with a non-finite value on either side are dropped. Else two independent
  /// samples, their non-finite values dropped.
  bool paired = false;
  /// Fewest complete pairs (values a side) for a stated number (>= 2): below, the spread's own
  /// uncertainty makes the interval of δ too short when the pairs are strongly correlated
  /// (coverage 0.83–0.85 at 3–5 pairs; docs/theory.md §9), and the verdict is too_few.
  std::size_t minimum_replicates = 10;
};

/// What the data say about a change.
enum class PowerVerdict {
  detected,       ///< crossings_needed holds the answer
  no_change,      ///< the interval of δ includes 0: not even the direction is established
  not_supported,  ///< a change, but the n it needs is more than the replicates can speak for
  beyond_plan,    ///< a resolved change that needs more crossings than the plan's largest n
  no_spread,      ///< neither sample varies (identical replicates): nothing can be said
  too_few,        ///< fewer than options.minimum_replicates pairs (values a side) for a number
};

/// "detected", "no_change", "not_supported", "beyond_plan", "no_spread", "too_few".
const char* to_string(PowerVerdict verdict);

/// The separability of reference and changed for a mean over n crossings.
struct PowerPoint {
  std::size_t n_crossings = 0;  ///< n
  /// n <= supported_crossings; else the point values and upper bounds are NaN (the lower bounds
  /// hold at any n)
  bool supported = false;
  double auc = 0;      ///< AUC_n = Φ(√n |δ̂|), in [0.5, 1] [-]
  double auc_low = 0;  ///< its (1 − α) interval, in [0.5, 1] [-]
  double auc_high = 0;
  double detection_rate = 0;  ///< at options.false_alarm_rate [-]
  double detection_low = 0;   ///< its interval [-]
  double detection_high = 0;
};

/// The answer of analyse_power. Statistics that cannot be formed are NaN.
struct PowerAnalysis {
  std::size_t n_reference = 0;  ///< finite reference values used
  std::size_t n_changed = 0;    ///< finite changed values used
  bool paired = false;          ///< analysed as pairs (n_reference = n_changed = the pairs)
  double auc_rank = 0;          ///< P(C > R) + ½ P(C = R), one crossing, no model [-]
  double auc_rank_low = 0;      ///< DeLong's (1 − α) interval, clipped to [0, 1] [-]
  double auc_rank_high = 0;
  double mean_change = 0;      ///< Δ̂ = mean C − mean R [indicator unit]
  double mean_change_low = 0;  ///< its (1 − α) t interval [indicator unit]
  double mean_change_high = 0;
  double effect = 0;      ///< δ̂ = Δ̂ / √(s_R² + s_C²), signed [-]
  double effect_low = 0;  ///< its (1 − α) interval [-]
  double effect_high = 0;
  double effect_se = 0;  ///< standard error of δ̂ [-]
  int direction = 0;     ///< +1 / −1 when established (the interval of Δ excludes 0), else 0
  /// n_sup: the most crossings the data support (+inf when the effect is known exactly).
  double supported_crossings = 0;
  /// The crossings the lower bound needs, (Φ⁻¹(target)/δ_low)², continuous; NaN unless a
  /// direction is established.
  double crossings_required = 0;
  /// The point estimate (Φ⁻¹(target)/|δ̂|)², continuous: what the change needs if it is as large
  /// as estimated; NaN without spread, +inf when δ̂ = 0.
  double crossings_estimate = 0;
  std::vector<PowerPoint> points;  ///< one per options.crossings, in that order
  PowerVerdict verdict = PowerVerdict::too_few;
  /// The smallest n of the plan whose lower bound reaches the target, for a resolved change
  /// (verdict detected).
  std::optional<std::size_t> crossings_needed;
  /// For not_supported: about how many replicates (pairs) would resolve the change, if it is as
  /// large as estimated (the interval's half-width halved against |δ̂|).
  std::optional<std::size_t> replicates_needed;
};

/// A count of crossings or replicates estimated as a real number, rounded up ("1046"); past 10^12
/// in exponent form, so that no estimate overflows an integer.
std::string rounded_up_count(double x);

/// One sentence for a verdict, as printed in answer.md (e.g. "not supported by 30 replicates:
/// about 140 needed").
std::string verdict_text(const PowerAnalysis& analysis, const PowerAnalysisOptions& options);

/// The power analysis of `changed` against `reference` (one value a crossing; non-finite values
/// are failed crossings and dropped). Throws PreconditionError for options outside their ranges
/// or paired samples of different sizes.
PowerAnalysis analyse_power(const std::vector<double>& reference,
                            const std::vector<double>& changed,
                            const PowerAnalysisOptions& options = {});

/// Directional AUC P(C > R) + ½ P(C = R) over all pairs of a finite `changed` value C and a finite
/// `reference` value R [-], exact, in O((m + k) log(m + k)). NaN if either side has no finite
/// value. roc_auc_decrease (detectability.hpp) is the same statistic for a fall.
double roc_auc(const std::vector<double>& reference, const std::vector<double>& changed);

/// The inverse of the standard normal distribution function Φ (Boost.Math; Φ itself:
/// distribution.hpp).
double standard_normal_quantile(double p);

}  // namespace vbi
