// Every integrator as a user runs it: `vbi run` with each of generalized-α, HHT-α, Bathe and the
// central difference writes its run with the factorisations its design implies and the crossing
// every other integrator computes, and `vbi study` takes `solver.integrator` as an axis.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_vbi.hpp"

namespace {

using vbi::test::read_file;
using vbi::test::run_vbi;

/// max |column| of a history.csv.
double peak(const std::string& history, const std::string& column) {
  std::istringstream in(history);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::size_t j = 0;
  while (j < names.size() && names[j] != column) ++j;
  REQUIRE(j < names.size());
  double m = 0.0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t k = 0; k <= j; ++k) std::getline(row, cell, ',');
    m = std::max(m, std::abs(std::stod(cell)));
  }
  return m;
}

}  // namespace

TEST_CASE("vbi run: each new integrator runs the seed crossing, the same crossing to its accuracy",
          "[app]") {
  const std::string out = "integrators_cli_run";
  // The reference: Newmark at 25 µs (time error ~1e-7 of the peaks).
  REQUIRE(run_vbi("run --solver.integrator newmark --solver.dt 2.5e-5 --out " + out).status == 0);
  const std::string reference = read_file(out + "/history.csv");
  const double deck = peak(reference, "bridge_mid_disp"), axle = peak(reference, "axle1_acc");
  struct Case {
    std::string options;
    long factorizations;
    double tolerance;  // of the peaks, relative: the integrator's error at its step
  };
  const std::map<std::string, Case> cases = {
      // At 1 ms (measured 1e-5 to 1.2e-4 of the peaks; Newmark's own 1.3e-5) and, for the
      // central difference, at the reference's step (measured 3e-7).
      {"generalized_alpha", {"", 1, 2e-4}},
      {"hht", {"--solver.hht_alpha -0.05", 1, 4e-4}},
      {"bathe", {"--solver.bathe_gamma 0.5", 2, 5e-5}},
      {"central_difference", {"--solver.dt 2.5e-5", 1, 2e-6}},
  };
  for (const auto& [name, c] : cases) {
    INFO(name);
    const auto r = run_vbi("run --solver.integrator " + name + " " + c.options + " --out " + out);
    REQUIRE(r.status == 0);
    const std::string run = read_file(out + "/run.json");
    CHECK_THAT(run, Catch::Contains("\"solver.integrator\": \"" + name + "\""));
    CHECK_THAT(run, Catch::Contains("\"n_bridge_factorizations\": " +
                                    std::to_string(c.factorizations) + ","));
    const std::string history = read_file(out + "/history.csv");
    CHECK(std::abs(peak(history, "bridge_mid_disp") - deck) <= c.tolerance * deck);
    CHECK(std::abs(peak(history, "axle1_acc") - axle) <= c.tolerance * axle);
  }
  std::system(("rm -rf " + out).c_str());
}

TEST_CASE("vbi study: solver.integrator as an axis, the new integrators in one grid", "[app]") {
  const std::string out = "integrators_cli_study";
  std::system(("rm -rf " + out).c_str());
  // One deterministic crossing a cell and level (smooth road), at a step every one of them is
  // stable and accurate at: the cells differ in their integrator alone.
  const auto r = run_vbi(
      "study --study.axis.solver.integrator 'newmark|generalized_alpha|hht|bathe|"
      "central_difference' --solver.dt 2.5e-5 --ensemble.damping_ratios 0,0.05 "
      "--study.replicates 1 --study.signals axle1_acc,bridge_mid_acc --study.indicators rms "
      "--study.sampling_rate 250 --study.anti_alias 50 --threads 2 --out " +
      out);
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("10 samples (0 failed)"));
  const std::string samples = read_file(out + "/samples.csv");
  for (const std::string name : {"generalized_alpha", "hht", "bathe", "central_difference"})
    CHECK_THAT(samples, Catch::Contains("," + name + ","));
  std::system(("rm -rf " + out).c_str());
}
