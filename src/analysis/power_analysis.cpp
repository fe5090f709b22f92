#include "vbi/analysis/power_analysis.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "vbi/analysis/distribution.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"

namespace vbi {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

double mean_of(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

// Sample variance (denominator size − 1) of x about its mean.
double variance_of(const std::vector<double>& x) {
  const double m = mean_of(x);
  double sum = 0;
  for (double v : x) sum += (v - m) * (v - m);
  return sum / static_cast<double>(x.size() - 1);
}

// Student's t quantile q on `df` degrees of freedom (df = +inf: the normal one).
double t_quantile(double q, double df) {
  if (!(df < infinity)) return standard_normal_quantile(q);
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), q);
}

// Midranks (1-based; tied values share the mean of their ranks) of x.
std::vector<double> midranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&x](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && x[order[j]] == x[order[i]]) ++j;
    const double shared = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i + 1 .. j
    for (std::size_t k = i; k < j; ++k) rank[order[k]] = shared;
    i = j;
  }
  return rank;
}

// DeLong's placement values through midranks (Sun & Xu 2014): for each changed value the
// fraction of reference values below it (ties ½), for each reference value the fraction of
// changed values above it (ties ½). Their means are both the Mann–Whitney AUC.
struct Placements {
  std::vector<double> of_changed, of_reference;
};

Placements placements(const std::vector<double>& r, const std::vector<double>& c) {
  std::vector<double> pooled(r);
  pooled.insert(pooled.end(), c.begin(), c.end());
  const std::vector<double> rank_pooled = midranks(pooled);
  const std::vector<double> rank_r = midranks(r), rank_c = midranks(c);
  const auto m = static_cast<double>(r.size()), k = static_cast<double>(c.size());
  Placements p;
  p.of_changed.resize(c.size());
  p.of_reference.resize(r.size());
  // The midrank of c_j among all values less its midrank among c: #R < c_j + ½ #R = c_j.
  for (std::size_t j = 0; j < c.size(); ++j)
    p.of_changed[j] = (rank_pooled[r.size() + j] - rank_c[j]) / m;
  for (std::size_t i = 0; i < r.size(); ++i)
    p.of_reference[i] = 1.0 - (rank_pooled[i] - rank_r[i]) / k;
  return p;
}

// The standard error of the Mann–Whitney AUC (DeLong, DeLong & Clarke-Pearson 1988): the
// variance of its Hoeffding projection; paired, the two placements of a replicate are one term.
double rank_auc_se(const std::vector<double>& r, const std::vector<double>& c, bool paired) {
  const Placements p = placements(r, c);
  if (paired) {
    std::vector<double> sum(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) sum[i] = p.of_changed[i] + p.of_reference[i];
    return std::sqrt(variance_of(sum) / static_cast<double>(r.size()));
  }
  return std::sqrt(variance_of(p.of_changed) / static_cast<double>(c.size()) +
                   variance_of(p.of_reference) / static_cast<double>(r.size()));
}

// The moments of δ̂ = Δ̂ / S: the estimate, its standard error by the delta method over the
// influence values ψ of every replicate (Δ̂ and S² = s_R² + s_C² perturbed together), the
// standard error of Δ̂ and the degrees of freedom of the t intervals.
struct EffectEstimate {
  double change = 0, change_se = 0;  // Δ̂ and its standard error [indicator unit]
  double spread = 0;                 // S [indicator unit]
  double effect = 0, effect_se = 0;  // δ̂ and its standard error [-]
  double sigma_r = 0, sigma_c = 0;   // the sample standard deviations [indicator unit]
  double df = 0;                     // of the t intervals
};

EffectEstimate estimate_effect(const std::vector<double>& r, const std::vector<double>& c,
                               bool paired) {
  EffectEstimate e;
  const double mr = mean_of(r), mc = mean_of(c);
  const double vr = variance_of(r), vc = variance_of(c);
  e.change = mc - mr;
  e.sigma_r = std::sqrt(vr);
  e.sigma_c = std::sqrt(vc);
  e.spread = std::sqrt(vr + vc);
  e.effect = e.change / e.spread;
  // ∂δ/∂Δ = 1/S, ∂δ/∂S² = −Δ/(2 S³); the influence of S² of a value x is (x − x̄)² (+ const).
  const double d_change = 1.0 / e.spread;
  const double d_square = -e.change / (2.0 * e.spread * e.spread * e.spread);
  if (paired) {
    const std::size_t p = r.size();
    std::vector<double> difference(p), psi(p);
    for (std::size_t i = 0; i < p; ++i) {
      difference[i] = c[i] - r[i];
      const double f = (r[i] - mr) * (r[i] - mr) + (c[i] - mc) * (c[i] - mc);
      psi[i] = d_change * difference[i] + d_square * f;
    }
    e.change_se = std::sqrt(variance_of(difference) / static_cast<double>(p));
    e.effect_se = std::sqrt(variance_of(psi) / static_cast<double>(p));
    e.df = static_cast<double>(p - 1);
    return e;
  }
  const auto side = [&](const std::vector<double>& x, double m, double sign) {
    std::vector<double> psi(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      psi[i] = sign * d_change * x[i] + d_square * (x[i] - m) * (x[i] - m);
    return variance_of(psi) / static_cast<double>(x.size());
  };
  e.effect_se = std::sqrt(side(r, mr, -1.0) + side(c, mc, 1.0));
  const double a = vr / static_cast<double>(r.size()), b = vc / static_cast<double>(c.size());
  e.change_se = std::sqrt(a + b);
  // Welch–Satterthwaite; +inf (the normal quantile) when neither side varies.
  const double denominator =
      a * a / static_cast<double>(r.size() - 1) + b * b / static_cast<double>(c.size() - 1);
  e.df = denominator > 0 ? (a + b) * (a + b) / denominator : infinity;
  return e;
}

// |x| folded onto the side of the change: for an interval [low, high] of a signed quantity, the
// bounds of its magnitude (low 0 when the interval holds 0).
struct Folded {
  double low, high;
};

Folded fold(double low, double high) {
  if (low > 0) return {low, high};
  if (high < 0) return {-high, -low};
  return {0.0, std::max(-low, high)};
}

// The values analysed: the complete pairs (paired) or each side's finite values.
void usable_values(const std::vector<double>& reference, const std::vector<double>& changed,
                   bool paired, std::vector<double>& r, std::vector<double>& c) {
  if (paired) {
    for (std::size_t i = 0; i < reference.size(); ++i)
      if (std::isfinite(reference[i]) && std::isfinite(changed[i])) {
        r.push_back(reference[i]);
        c.push_back(changed[i]);
      }
    return;
  }
  for (double v : reference)
    if (std::isfinite(v)) r.push_back(v);
  for (double v : changed)
    if (std::isfinite(v)) c.push_back(v);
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
  if (!(o.false_detection > 0.0 && o.false_detection <= 0.5))
    refuse("false_detection " + format_number(o.false_detection), "must be in (0, 0.5]");
  if (!(o.false_alarm_rate > 0.0 && o.false_alarm_rate < 1.0))
    refuse("false_alarm_rate " + format_number(o.false_alarm_rate), "must be in (0, 1)");
  if (o.minimum_replicates < 2)
    refuse("minimum_replicates " + std::to_string(o.minimum_replicates), "must be >= 2");
}

}  // namespace

double standard_normal_quantile(double p) {
  return boost::math::quantile(boost::math::normal_distribution<double>(), p);
}

const char* to_string(PowerVerdict verdict) {
  switch (verdict) {
    case PowerVerdict::detected:
      return "detected";
    case PowerVerdict::no_change:
      return "no_change";
    case PowerVerdict::not_supported:
      return "not_supported";
    case PowerVerdict::beyond_plan:
      return "beyond_plan";
    case PowerVerdict::no_spread:
      return "no_spread";
    case PowerVerdict::too_few:
      return "too_few";
  }
  return "unknown";
}

std::string rounded_up_count(double x) {
  if (!(x < 1e12)) return format_number(x);
  return std::to_string(static_cast<long long>(std::ceil(x)));
}

std::string verdict_text(const PowerAnalysis& a, const PowerAnalysisOptions& o) {
  const std::size_t replicates = std::min(a.n_reference, a.n_changed);
  const std::string r = std::to_string(replicates) + (a.paired ? " replicates" : " values a side");
  switch (a.verdict) {
    case PowerVerdict::detected:
      return std::to_string(*a.crossings_needed);
    case PowerVerdict::no_change:
      return "no change established";
    case PowerVerdict::not_supported:
      return "not supported by " + r + ": about " + rounded_up_count(a.crossings_estimate) +
             " crossings if the change is as estimated" +
             (a.replicates_needed ? "; about " + std::to_string(*a.replicates_needed) +
                                        " replicates would resolve it"
                                  : std::string());
    case PowerVerdict::beyond_plan: {
      const std::size_t largest = *std::max_element(o.crossings.begin(), o.crossings.end());
      return "not within the plan (> " + std::to_string(largest) + "; about " +
             rounded_up_count(a.crossings_required) + ")";
    }
    case PowerVerdict::no_spread:
      return "no spread: every replicate is the same";
    case PowerVerdict::too_few:
      return "too few replicates for a statement (" + std::to_string(replicates) + ", at least " +
             std::to_string(o.minimum_replicates) + " needed)";
  }
  return "";
}

double roc_auc(const std::vector<double>& reference, const std::vector<double>& changed) {
  std::vector<double> r, c;
  usable_values(reference, changed, false, r, c);
  if (r.empty() || c.empty()) return nan;
  std::sort(r.begin(), r.end());
  std::sort(c.begin(), c.end());
  // Twice the Mann–Whitney U in one merge pass: an integer, so the only rounding is the division.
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

namespace {

// Every statistic NaN, no point supported: what is left when nothing can be said.
void no_statement(PowerAnalysis& a, PowerVerdict verdict, const PowerAnalysisOptions& options) {
  a.verdict = verdict;
  a.auc_rank_low = a.auc_rank_high = a.mean_change_low = a.mean_change_high = nan;
  a.effect = a.effect_low = a.effect_high = a.effect_se = nan;
  a.supported_crossings = a.crossings_required = a.crossings_estimate = nan;
  for (std::size_t n : options.crossings)
    a.points.push_back({n, false, nan, nan, nan, nan, nan, nan});
}

// The intervals, the direction and the crossings the data support, require and estimate.
void set_intervals(PowerAnalysis& a, const EffectEstimate& e, double t, double target_probit) {
  a.mean_change_low = e.change - t * e.change_se;
  a.mean_change_high = e.change + t * e.change_se;
  a.effect = e.effect;
  a.effect_se = e.effect_se;
  a.effect_low = e.effect - t * e.effect_se;
  a.effect_high = e.effect + t * e.effect_se;
  // The direction from the t interval of Δ alone: the paired (Welch) t-test of "no change". The
  // delta-method interval of δ also perturbs S, whose skewness terms can narrow it by chance in a
  // small skewed sample (measured: 9.5 % of null cells of 20 log-normal values a side).
  a.direction = a.mean_change_low > 0 ? 1 : (a.mean_change_high < 0 ? -1 : 0);
  a.supported_crossings =
      e.effect_se > 0 ? std::pow(target_probit / (t * e.effect_se), 2) : infinity;
  a.crossings_estimate = e.effect != 0 ? std::pow(target_probit / std::abs(e.effect), 2) : infinity;
}

// The bounds of |δ| on the side of the change: low 0 without an established direction, or when
// the interval of δ reaches across zero against it.
Folded effect_magnitude(const PowerAnalysis& a) {
  Folded effect = fold(a.effect_low, a.effect_high);
  if (a.direction == 0 || (a.direction > 0 ? a.effect_low <= 0 : a.effect_high >= 0))
    effect.low = 0.0;
  return effect;
}

// The points of the plan and, for a resolved change, the smallest n whose lower bound reaches
// the target.
void power_points(PowerAnalysis& a, const EffectEstimate& e, const Folded& effect, bool resolved,
                  const PowerAnalysisOptions& options) {
  const Folded change = fold(a.mean_change_low, a.mean_change_high);
  // The model's detection rate for n crossings at a change of magnitude |Δ|.
  const double z_alarm = standard_normal_quantile(1.0 - options.false_alarm_rate);
  const auto detection = [&](double root_n, double magnitude) {
    return standard_normal_cdf((root_n * magnitude - z_alarm * e.sigma_r) / e.sigma_c);
  };
  for (std::size_t n : options.crossings) {
    PowerPoint pt;
    pt.n_crossings = n;
    pt.supported = static_cast<double>(n) <= a.supported_crossings;
    const double root_n = std::sqrt(static_cast<double>(n));
    // The lower bounds hold at any n; the point and the upper bound only where the data support
    // n (beyond, they are mostly the chance in δ̂, amplified by √n).
    pt.auc_low = standard_normal_cdf(root_n * effect.low);
    pt.detection_low = detection(root_n, change.low);
    if (pt.supported) {
      pt.auc = standard_normal_cdf(root_n * std::abs(e.effect));
      pt.auc_high = standard_normal_cdf(root_n * effect.high);
      pt.detection_rate = detection(root_n, std::abs(e.change));
      pt.detection_high = detection(root_n, change.high);
    } else {
      pt.auc = pt.auc_high = pt.detection_rate = pt.detection_high = nan;
    }
    if (resolved && pt.auc_low >= options.target_auc &&
        (!a.crossings_needed || n < *a.crossings_needed))
      a.crossings_needed = n;
    a.points.push_back(pt);
  }
}

// The verdict, and for a change not resolved the replicates that would resolve it if it is as
// large as estimated: |δ̂| >= 2 t SE' with SE' = SE √(p / p').
void decide(PowerAnalysis& a, const EffectEstimate& e, double t, bool resolved, std::size_t pairs,
            const PowerAnalysisOptions& options) {
  if (a.direction == 0) {
    a.verdict = PowerVerdict::no_change;
  } else if (a.crossings_needed) {
    a.verdict = PowerVerdict::detected;
  } else if (!resolved) {
    a.verdict = PowerVerdict::not_supported;
    const double ratio = 2.0 * t * e.effect_se / std::abs(e.effect);
    const double needed = std::ceil(static_cast<double>(pairs) * ratio * ratio);
    if (needed < 1e15) a.replicates_needed = static_cast<std::size_t>(needed);
  } else {
    a.verdict = PowerVerdict::beyond_plan;
  }
  // Too few replicates to state a number (or to ask for more of them): the statistics stay.
  if (pairs < options.minimum_replicates && a.direction != 0) {
    a.verdict = PowerVerdict::too_few;
    a.crossings_needed.reset();
    a.replicates_needed.reset();
  }
}

}  // namespace

PowerAnalysis analyse_power(const std::vector<double>& reference,
                            const std::vector<double>& changed,
                            const PowerAnalysisOptions& options) {
  check_options(options);
  if (options.paired && reference.size() != changed.size())
    throw PreconditionError(
        "analyse_power",
        std::to_string(reference.size()) + " and " + std::to_string(changed.size()) + " values",
        "paired samples must be of one size");
  std::vector<double> r, c;
  usable_values(reference, changed, options.paired, r, c);
  PowerAnalysis a;
  a.paired = options.paired;
  a.n_reference = r.size();
  a.n_changed = c.size();
  if (r.size() < 2 || c.size() < 2) {
    a.auc_rank = a.mean_change = nan;
    no_statement(a, PowerVerdict::too_few, options);
    return a;
  }
  a.auc_rank = roc_auc(r, c);
  const EffectEstimate e = estimate_effect(r, c, options.paired);
  a.mean_change = e.change;
  if (!(e.spread > 0)) {
    no_statement(a, PowerVerdict::no_spread, options);
    return a;
  }
  const double alpha = options.false_detection;
  const double z = standard_normal_quantile(1.0 - alpha / 2);
  const double auc_se = rank_auc_se(r, c, options.paired);
  a.auc_rank_low = std::max(0.0, a.auc_rank - z * auc_se);
  a.auc_rank_high = std::min(1.0, a.auc_rank + z * auc_se);

  const double t = t_quantile(1.0 - alpha / 2, e.df);
  const double target_probit = standard_normal_quantile(options.target_auc);
  set_intervals(a, e, t, target_probit);
  const Folded effect = effect_magnitude(a);
  a.crossings_required = a.direction != 0
                             ? (effect.low > 0 ? std::pow(target_probit / effect.low, 2) : infinity)
                             : nan;
  // A statement needs the change resolved: crossings_required <= n_sup, i.e. δ_low >= t SE, so
  // that the stated n is at most 4 times the point estimate's (δ̂ = δ_low + t SE <= 2 δ_low).
  const bool resolved = a.direction != 0 && a.crossings_required <= a.supported_crossings;
  power_points(a, e, effect, resolved, options);
  decide(a, e, t, resolved, std::min(r.size(), c.size()), options);
  return a;
}

}  // namespace vbi
