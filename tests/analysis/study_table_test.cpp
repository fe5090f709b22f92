// The compact per-sample table the study outputs are written from (analysis/study_table): a
// sample's first ok record is kept, a failed one is replaced by an ok rerun (vbi merge of a
// rerun folder), and failed samples are not among the values the summary reads.
#include "vbi/analysis/study_table.hpp"

#include <catch2/catch.hpp>
#include <cmath>

TEST_CASE("study table: first ok record kept, a failed one replaced by an ok rerun", "[analysis]") {
  vbi::StudyPlan plan;
  plan.condition.key = "bridge.damping_ratio";
  plan.condition.values = {"0", "0.05"};
  plan.condition.labels = {"0", "0.05"};
  plan.replicates = 3;
  plan.signals = {"axle1_acc"};
  plan.indicators = {vbi::Indicator::rms};
  REQUIRE(plan.n_samples() == 6);
  vbi::StudyTable table(plan);
  vbi::SampleResult r;
  r.index = 4;
  r.status = vbi::SampleStatus::failed;
  r.message = "transient";
  r.indicators = {0.5};
  CHECK(table.add(r));
  CHECK(table.status(4) == vbi::SampleStatus::failed);
  CHECK(std::isnan(table.values(1, 0)[1]));  // a failed sample is not among the values
  CHECK(table.result(4).message == "transient");
  r.status = vbi::SampleStatus::ok;
  r.message.clear();
  r.indicators = {2.0};
  CHECK(table.add(r));  // the rerun replaces it
  CHECK(table.values(1, 0)[1] == 2.0);
  r.indicators = {3.0};
  CHECK_FALSE(table.add(r));  // a second ok record changes nothing
  CHECK(table.result(4).indicators == std::vector<double>{2.0});
  CHECK(table.n_done() == 1);
  CHECK_FALSE(table.cell_seen(0));
}
