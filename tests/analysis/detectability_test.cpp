#include "vbi/analysis/detectability.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace vbi;

TEST_CASE("AUC, paired fraction, effect size, percentiles", "[analysis]") {
  const std::vector<double> high{5, 6, 7, 8}, low{1, 2, 3, 4};
  CHECK(roc_auc_decrease(high, low) == 1.0);
  CHECK(roc_auc_decrease(low, high) == 0.0);
  CHECK(roc_auc_decrease(high, high) == 0.5);
  // Overlap: 1 2 3 4 against 3 4 5 6 -> pairs with x > y: (4,3) = 1, ties (3,3), (4,4) -> 1 + 1 = 2
  // of 16.
  CHECK(roc_auc_decrease({1, 2, 3, 4}, {3, 4, 5, 6}) == Approx(2.0 / 16.0));
  CHECK(paired_fraction_decrease({5, 5, 5, 5}, {4, 6, 4, std::nan("")}) == Approx(2.0 / 3.0));
  CHECK(effect_size_log({100, 100, 1000, 1000}, {10, 10, 100, 100}) ==
        Approx(1.0 / std::sqrt(1.0 / 3.0)));
  CHECK(percentile({4, 1, 3, 2}, 50) == Approx(2.5));
  CHECK(percentile({4, 1, 3, 2}, 0) == 1);
  CHECK(percentile({4, 1, 3, 2}, 100) == 4);
  CHECK(std::isnan(roc_auc_decrease({}, {1})));
}
