#pragma once
/// \file
/// Statistics that say whether a change in a damage indicator (here: the band power of a vehicle
/// signal around f1) can be told apart across many roads.

#include <optional>
#include <vector>

namespace vbi {

/// Area under the ROC curve for "the indicator falls from `reference` to `changed`": the
/// Mann–Whitney probability P(X_ref > X_changed) + ½ P(X_ref = X_changed) over all pairs [-].
/// 1 = always lower, 0.5 = indistinguishable. Empty inputs give NaN.
double roc_auc_decrease(const std::vector<double>& reference, const std::vector<double>& changed);

/// Paired fraction: over pairs (reference[i], changed[i]) on the same road, the fraction in which
/// the indicator falls [-]. Pairs with a NaN are skipped.
double paired_fraction_decrease(const std::vector<double>& reference,
                                const std::vector<double>& changed);

/// Cohen's d of log10 indicators (band powers are multiplicative): (mean_ref − mean_changed) /
/// pooled standard deviation [-]; positive when the indicator falls.
double effect_size_log(const std::vector<double>& reference, const std::vector<double>& changed);

/// Percentile p ∈ [0, 100] by linear interpolation between order statistics (NaNs skipped).
double percentile(std::vector<double> values, double p);

/// The same of values already finite and ascending, without the copy and the sort (several
/// percentiles of one sample).
double percentile_of_sorted(const std::vector<double>& values, double p);

/// Percentiles `ps` (ascending, each in [0, 100]) of the finite `values` by selection
/// (std::nth_element) instead of a sort: the same numbers, bit for bit, as percentile_of_sorted of
/// the sorted values, in O(size) for a few of them. Reorders `values`; writes out[0, ps.size()).
void percentiles_by_selection(std::vector<double>& values, const std::vector<double>& ps,
                              double* out);

}  // namespace vbi
