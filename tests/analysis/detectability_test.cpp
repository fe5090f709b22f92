#include "vbi/analysis/detectability.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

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

TEST_CASE("percentiles by selection: the bits of percentile(), ties and small sizes included",
          "[analysis]") {
  std::mt19937_64 engine(17);
  const std::vector<double> levels{0, 5, 50, 95, 100};
  for (std::size_t size : {1, 2, 3, 7, 20, 199, 2048}) {
    for (bool ties : {false, true}) {
      std::vector<double> values(size);
      for (double& v : values)
        v = ties ? static_cast<double>(engine() % 5)
                 : static_cast<double>(engine() >> 11) * 0x1.0p-53;
      std::vector<double> work = values;
      double out[5];
      percentiles_by_selection(work, levels, out);
      for (std::size_t k = 0; k < levels.size(); ++k) {
        CAPTURE(size, ties, levels[k]);
        CHECK(out[k] == percentile(values, levels[k]));
      }
    }
  }
  std::vector<double> none;
  double out[1];
  percentiles_by_selection(none, {50}, out);
  CHECK(std::isnan(out[0]));
}
