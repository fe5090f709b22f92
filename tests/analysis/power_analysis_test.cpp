#include "vbi/analysis/power_analysis.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"

// The statistics' calibration, coverage and power against closed forms are measured in
// validation/statistics; these are the definitions, by hand, and the edge cases.

using namespace vbi;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();

double brute_force_auc(const std::vector<double>& reference, const std::vector<double>& changed) {
  double wins = 0;
  for (double r : reference)
    for (double c : changed) wins += c > r ? 1.0 : (c == r ? 0.5 : 0.0);
  return wins / (static_cast<double>(reference.size()) * static_cast<double>(changed.size()));
}

// Six replicates: the changed value is the reference + about 1 (paired through a spread of 1..6).
const std::vector<double> six_reference{1, 2, 3, 4, 5, 6};
const std::vector<double> six_changed{1.9, 3.1, 3.8, 5.3, 6.0, 7.2};

// Paired, and a statement from 2 pairs on (a study's default needs 10): the decision's logic on
// samples small enough to check by hand.
PowerAnalysisOptions paired_options() {
  PowerAnalysisOptions o;
  o.paired = true;
  o.minimum_replicates = 2;
  return o;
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


TEST_CASE("power analysis: six pairs by hand (the delta-method interval, the supported n)",
          "[power]") {
  // Independent numbers (numpy, statistics.NormalDist; t(5, 0.975) = 2.570581835636314):
  // Δ̂ = 1.05, sd(C − R) = 0.187082869, S = √(s_R² + s_C²) = 2.71569512, δ̂ = 0.386641340,
  // influence values ψ_i = d_i/S − Δ̂ f_i / (2 S³), f_i = (r_i − r̄)² + (c_i − c̄)², SE = 0.0675856749;
  // δ in [0.212906831, 0.560375848]; n_sup = (Φ⁻¹(0.9) / (t SE))² = 54.4126644, required
  // (Φ⁻¹(0.9) / δ_low)² = 36.2320559: resolved, and the plan's first n above it is 50.
  const PowerAnalysis a = analyse_power(six_reference, six_changed, paired_options());
  CHECK(a.paired);
  CHECK(a.n_reference == 6);
  CHECK(a.mean_change == Approx(1.05).epsilon(1e-14));
  CHECK(a.mean_change_low == Approx(0.85366856930196766).epsilon(1e-12));
  CHECK(a.effect == Approx(0.38664133951729585).epsilon(1e-12));
  CHECK(a.effect_se == Approx(0.067585674884955219).epsilon(1e-12));
  CHECK(a.effect_low == Approx(0.21290683130880853).epsilon(1e-12));
  CHECK(a.effect_high == Approx(0.56037584772578319).epsilon(1e-12));
  CHECK(a.direction == 1);
  CHECK(a.supported_crossings == Approx(54.412664424256413).epsilon(1e-10));
  CHECK(a.crossings_required == Approx(36.232055940341681).epsilon(1e-10));
  CHECK(a.verdict == PowerVerdict::detected);
  REQUIRE(a.crossings_needed);
  CHECK(*a.crossings_needed == 50);
  // Rank AUC 0.652777…, DeLong's paired interval [0.583911663, 0.721643892].
  CHECK(a.auc_rank == Approx(0.65277777777777779).epsilon(1e-15));
  CHECK(a.auc_rank_low == Approx(0.58391166307727094).epsilon(1e-12));
  CHECK(a.auc_rank_high == Approx(0.72164389247828464).epsilon(1e-12));
  REQUIRE(a.points.size() == 7);
  CHECK(a.points[0].auc == Approx(0.65048912545946358).epsilon(1e-12));       // n = 1
  CHECK(a.points[0].auc_low == Approx(0.58430018303532649).epsilon(1e-12));
  CHECK(a.points[2].auc == Approx(0.80635882163385164).epsilon(1e-12));       // n = 5
  CHECK(a.points[2].auc_low == Approx(0.68298922294690056).epsilon(1e-12));
  CHECK(a.points[5].supported);  // n = 50 <= 54.4
  CHECK(a.points[5].auc_low >= 0.9);
  CHECK_FALSE(a.points[6].supported);  // n = 100: the point and upper bound are not stated
  CHECK(std::isnan(a.points[6].auc));
  CHECK(std::isnan(a.points[6].auc_high));
  CHECK(a.points[6].auc_low > a.points[5].auc_low);  // the lower bound holds at any n
  CHECK(verdict_text(a, paired_options()) == "50");
  // With the default minimum of 10 replicates the same six pairs state nothing.
  PowerAnalysisOptions study_default;
  study_default.paired = true;
  const PowerAnalysis few = analyse_power(six_reference, six_changed, study_default);
  CHECK(few.verdict == PowerVerdict::too_few);
  CHECK_FALSE(few.crossings_needed);
  CHECK(few.effect == a.effect);
  CHECK(verdict_text(few, study_default) ==
        "too few replicates for a statement (6, at least 10 needed)");
}

TEST_CASE("power analysis: AUC_n is two-sided, a fall gives the mirrored answer", "[power]") {
  std::vector<double> r = six_reference, c = six_changed;
  for (double& v : r) v = -v;
  for (double& v : c) v = -v;
  const PowerAnalysis up = analyse_power(six_reference, six_changed, paired_options());
  const PowerAnalysis down = analyse_power(r, c, paired_options());
  CHECK(down.direction == -1);
  CHECK(down.effect == Approx(-up.effect).epsilon(1e-15));
  CHECK(down.auc_rank == Approx(1.0 - up.auc_rank).epsilon(1e-15));
  CHECK(down.crossings_needed == up.crossings_needed);
  for (std::size_t i = 0; i < up.points.size(); ++i) {
    if (!up.points[i].supported) continue;
    CHECK(down.points[i].auc == Approx(up.points[i].auc).epsilon(1e-14));
    CHECK(down.points[i].auc_low == Approx(up.points[i].auc_low).epsilon(1e-14));
    CHECK(down.points[i].auc >= 0.5);
    CHECK(down.points[i].auc_low >= 0.5);
  }
}

TEST_CASE("power analysis: no established change states nothing, and no AUC falls below 0.5",
          "[power]") {
  // Pairs that differ by ±0.1 in turn: Δ̂ = 0, the t interval holds 0.
  const std::vector<double> r{1, 2, 3, 4, 5, 6}, c{1.1, 1.9, 3.1, 3.9, 5.1, 5.9};
  const PowerAnalysis a = analyse_power(r, c, paired_options());
  CHECK(a.direction == 0);
  CHECK(a.verdict == PowerVerdict::no_change);
  CHECK_FALSE(a.crossings_needed);
  for (const PowerPoint& pt : a.points) {
    CHECK(pt.auc_low == 0.5);
    if (pt.supported) CHECK(pt.auc >= 0.5);
  }
  CHECK(verdict_text(a, paired_options()) == "no change established");
}

TEST_CASE("power analysis: a change too uncertain to size asks for more replicates", "[power]") {
  // Five pairs with a clear but noisy rise: the t-test establishes it, the interval of δ does not
  // pin it within a factor of two.
  const std::vector<double> r{1, 2, 3, 4, 5}, c{1.6, 2.3, 3.9, 4.4, 5.5};
  const PowerAnalysis a = analyse_power(r, c, paired_options());
  CHECK(a.direction == 1);
  CHECK(a.verdict == PowerVerdict::not_supported);
  CHECK_FALSE(a.crossings_needed);
  REQUIRE(a.replicates_needed);
  CHECK(*a.replicates_needed > 5);
  // The estimate it gives: the half-width 2 t SE against |δ̂|, scaled as 1/√p.
  const double t4 = 2.7764451051977987;  // t(4, 0.975)
  const double ratio = 2 * t4 * a.effect_se / a.effect;
  CHECK(*a.replicates_needed == static_cast<std::size_t>(std::ceil(5 * ratio * ratio)));
  const double estimate = std::pow(1.2815515655446004 / a.effect, 2);  // (Φ⁻¹(0.9) / δ̂)²
  CHECK(a.crossings_estimate == Approx(estimate).epsilon(1e-12));
  CHECK(verdict_text(a, paired_options()) ==
        "not supported by 5 replicates: about " +
            std::to_string(static_cast<long long>(std::ceil(estimate))) +
            " crossings if the change is as estimated; about " +
            std::to_string(*a.replicates_needed) + " replicates would resolve it");
}

TEST_CASE("power analysis: a resolved change beyond the plan says so", "[power]") {
  // 2 000 independent values a side, uniform on [0, 1) and shifted by 0.06 (δ ≈ 0.15): resolved,
  // but the lower bound of AUC_100 stays below 0.9.
  std::vector<double> r, c;
  std::mt19937_64 engine(5);
  for (int i = 0; i < 2000; ++i) {
    const double x = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    const double y = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    r.push_back(x);
    c.push_back(y + 0.06);
  }
  PowerAnalysisOptions o;  // independent
  const PowerAnalysis a = analyse_power(r, c, o);
  CHECK(a.direction == 1);
  CHECK(a.verdict == PowerVerdict::beyond_plan);
  CHECK(a.crossings_required > 100);
  CHECK(a.crossings_required <= a.supported_crossings);
  CHECK(verdict_text(a, o).rfind("not within the plan (> 100; about ", 0) == 0);
}

TEST_CASE("power analysis: identical replicates and too few values state nothing", "[power]") {
  // No spread at all (every replicate the same): nothing to say, whatever the difference.
  const PowerAnalysis flat = analyse_power({2, 2, 2}, {3, 3, 3}, paired_options());
  CHECK(flat.verdict == PowerVerdict::no_spread);
  CHECK_FALSE(flat.crossings_needed);
  CHECK(flat.auc_rank == 1.0);
  CHECK(std::isnan(flat.effect));
  CHECK(verdict_text(flat, paired_options()) == "no spread: every replicate is the same");
  // The same values on both sides (a null study of a deterministic bridge): no change.
  const PowerAnalysis same = analyse_power(six_reference, six_reference, paired_options());
  CHECK(same.verdict == PowerVerdict::no_change);
  CHECK(same.effect == 0.0);
  // One pair: too few.
  const PowerAnalysis one = analyse_power({1, not_a_number}, {2, 3}, paired_options());
  CHECK(one.n_reference == 1);
  CHECK(one.verdict == PowerVerdict::too_few);
  CHECK(std::isnan(one.auc_rank));
  for (const PowerPoint& pt : one.points) CHECK(std::isnan(pt.auc));
}

TEST_CASE("power analysis: failed crossings drop their pair (paired) or their value", "[power]") {
  std::vector<double> r = six_reference, c = six_changed;
  r.push_back(not_a_number);
  c.push_back(10);
  r.push_back(7);
  c.push_back(std::numeric_limits<double>::infinity());
  const PowerAnalysis paired = analyse_power(r, c, paired_options());
  const PowerAnalysis clean = analyse_power(six_reference, six_changed, paired_options());
  CHECK(paired.n_reference == 6);
  CHECK(paired.effect == clean.effect);
  CHECK(paired.crossings_needed == clean.crossings_needed);
  PowerAnalysisOptions independent;
  const PowerAnalysis unpaired = analyse_power(r, c, independent);
  CHECK(unpaired.n_reference == 7);
  CHECK(unpaired.n_changed == 7);
}

TEST_CASE("power analysis: independent samples use Welch's interval", "[power]") {
  const std::vector<double> r{1, 2, 3, 4}, c{3, 5, 7, 9, 11, 13};
  PowerAnalysisOptions o;
  const PowerAnalysis a = analyse_power(r, c, o);
  // Δ̂ = 8 − 2.5; SE² = s_R²/4 + s_C²/6 = (5/3)/4 + 14/6; Welch's degrees of freedom
  // (a + b)² / (a²/3 + b²/5) = 6.9169; t(6.9169, 0.975) = 2.368 (the t interval's half-width is
  // checked against its own formula with that quantile, bounded by t(6) and t(7)).
  const double a2 = (5.0 / 3.0) / 4.0, b2 = 14.0 / 6.0;
  const double se = std::sqrt(a2 + b2);
  const double half = a.mean_change_high - a.mean_change;
  CHECK(a.mean_change == Approx(5.5));
  CHECK(half / se > 2.364624251592785);  // t(7, 0.975)
  CHECK(half / se < 2.446911851144969);  // t(6, 0.975)
  CHECK(a.mean_change_low == Approx(a.mean_change - half));
}

TEST_CASE("power analysis: options outside their ranges are refused", "[power]") {
  const auto refused = [](PowerAnalysisOptions o) {
    CHECK_THROWS_AS(analyse_power({1, 2, 3}, {2, 3, 4}, o), PreconditionError);
  };
  PowerAnalysisOptions o;
  o.crossings = {};
  refused(o);
  o = {};
  o.crossings = {1, 0};
  refused(o);
  for (double t : {0.5, 1.0, not_a_number}) {
    o = {};
    o.target_auc = t;
    refused(o);
  }
  for (double alpha : {0.0, 0.6, not_a_number}) {
    o = {};
    o.false_detection = alpha;
    refused(o);
  }
  for (double fa : {0.0, 1.0}) {
    o = {};
    o.false_alarm_rate = fa;
    refused(o);
  }
  o = {};
  o.minimum_replicates = 1;
  refused(o);
  o = {};
  o.paired = true;
  CHECK_THROWS_AS(analyse_power({1, 2, 3}, {2, 3}, o), PreconditionError);
}

TEST_CASE("power analysis: an input moved by 1e-9 states no number of crossings", "[power]") {
  // 200 replicates of a spread of about 1, the changed level the same values + 1e-9 on every
  // replicate: the paired test sees an exact shift, but AUC_100 stays at chance.
  std::mt19937_64 engine(23);
  std::vector<double> r, c;
  for (int i = 0; i < 200; ++i) {
    r.push_back(static_cast<double>(engine() >> 11) * 0x1.0p-53 * 3.5);
    c.push_back(r.back() + 1e-9);
  }
  PowerAnalysisOptions o;
  o.paired = true;
  const PowerAnalysis a = analyse_power(r, c, o);
  CHECK_FALSE(a.crossings_needed);
  CHECK(a.verdict != PowerVerdict::detected);
  for (const PowerPoint& pt : a.points) CHECK(pt.auc_low < 0.51);
}
