// Input a user can act on: an unknown option, a misspelt axis key, a list written with the wrong
// separator and an unknown signal each get one line saying what was meant or what is valid.
#include <catch2/catch.hpp>
#include <string>

#include "../support/run_vbi.hpp"

namespace {

/// Runs vbi with `args`; checks the one-line refusal (exit 2) and returns it.
std::string refusal(const std::string& args) {
  INFO("vbi " << args);
  const vbi::test::CommandResult r = vbi::test::run_vbi(args);
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  return r.out;
}

const std::string smooth_study =
    " --road.profile smooth --vehicle.start -20 --ensemble.damping_ratios 0,0.05 --out "
    "input_errors_cli_unused";

}  // namespace

TEST_CASE("input errors: an unknown option names the nearest one", "[app][input]") {
  CHECK(refusal("run --bridg.spans 15") ==
        "vbi: error: --bridg.spans: unknown option or key; did you mean --bridge.spans? (see vbi "
        "--help)\n");
  CHECK_THAT(refusal("run --vehicle.sped 20"), Catch::Contains("did you mean --vehicle.speed?"));
  // Nothing near: no guess.
  CHECK(refusal("run --colour red") ==
        "vbi: error: --colour: unknown option or key (see vbi --help)\n");
}

TEST_CASE("input errors: study axes over a misspelt key, and levels written as a list",
          "[app][input]") {
  CHECK_THAT(refusal("study --study.axis.vehicle.sped '10|15'" + smooth_study),
             Catch::Contains("'vehicle.sped' is not a key; did you mean vehicle.speed?"));
  CHECK_THAT(refusal("study --study.condition vehicle.sped --study.levels '10|15'" + smooth_study),
             Catch::Contains("did you mean vehicle.speed?"));
  CHECK(refusal("study --study.axis.vehicle.speed 10,15" + smooth_study) ==
        "vbi: error: study.axis.vehicle.speed: vehicle.speed = '10,15': must be a finite number "
        "(one value, not a list); the levels of study.axis.vehicle.speed are separated by '|' "
        "(e.g. 10 | 15), not ','\n");
  // A list key takes commas within a level: no such hint there.
  CHECK_THAT(refusal("study --study.axis.bridge.spans '15,x|20'" + smooth_study),
             !Catch::Contains("separated by '|'"));
}

TEST_CASE("input errors: an unknown study signal lists the valid ones", "[app][input]") {
  const std::string line = refusal("study --study.signals axle1_ac" + smooth_study);
  CHECK_THAT(line,
             Catch::StartsWith("vbi: error: study.signals = 'axle1_ac': is a signal of none "
                               "of the study's cells; did you mean axle1_acc or axle2_acc? The "
                               "first cell's signals: x_front, "));
  CHECK_THAT(line, Catch::Contains(", body_acc, "));
}
