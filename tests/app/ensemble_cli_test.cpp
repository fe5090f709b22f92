// `vbi ensemble` as a user runs it: results identical for any --threads, --resume after an
// interruption loses no finished sample and recomputes none, SIGINT stops cleanly, bad plans.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "../support/run_vbi.hpp"

namespace {

using Result = vbi::test::CommandResult;

Result run(const std::string& args) { return vbi::test::run_vbi(args); }
std::string slurp(const std::string& path) { return vbi::test::read_file(path); }

long count_lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

const std::string plan =
    " --road.profile iso8608 --vehicle.start -20 --ensemble.damping_ratios 0,0.05 "
    "--ensemble.profiles 4"
    " --ensemble.noise 0.01 --ensemble.speed_scatter 0.5";

}  // namespace

TEST_CASE("ensemble: identical samples.csv for any --threads", "[app][ensemble]") {
  std::system("rm -rf ens_t1 ens_t2");
  REQUIRE(run("ensemble" + plan + " --threads 1 --out ens_t1").status == 0);
  REQUIRE(run("ensemble" + plan + " --threads 2 --out ens_t2").status == 0);
  const std::string one = slurp("ens_t1/samples.csv");
  CHECK(count_lines(one) == 1 + 8);
  CHECK(one == slurp("ens_t2/samples.csv"));
  CHECK(slurp("ens_t1/psd_axle_difference.csv") == slurp("ens_t2/psd_axle_difference.csv"));
  CHECK_THAT(slurp("ens_t1/summary.json"), Catch::Contains("\"auc\"") &&
                                               Catch::Contains("\"paired_fraction\"") &&
                                               Catch::Contains("\"smallest_detectable_change\""));
  CHECK_THAT(one,
             Catch::StartsWith(
                 "index,vehicle,road_class,damping_ratio,speed,seed,status,axle1_acc_band_power"));
  std::system("rm -rf ens_t1 ens_t2");
}

TEST_CASE("ensemble: --resume finishes an interrupted plan without recomputing",
          "[app][ensemble]") {
  std::system("rm -rf ens_full ens_cut");
  REQUIRE(run("ensemble" + plan + " --out ens_full").status == 0);
  REQUIRE(run("ensemble" + plan + " --out ens_cut").status == 0);
  // Simulate a kill after three finished samples: keep three journal lines, drop the outputs.
  std::system(
      "head -n 3 ens_cut/journal.jsonl > ens_cut/j && mv ens_cut/j ens_cut/journal.jsonl && "
      "rm ens_cut/samples.csv ens_cut/summary.json");
  const Result resumed = run("ensemble" + plan + " --out ens_cut --resume");
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out, Catch::Contains("5 of 8 samples to run (resumed)"));
  CHECK(slurp("ens_cut/samples.csv") == slurp("ens_full/samples.csv"));
  // Another plan's folder is refused.
  const Result other = run("ensemble" + plan + " --ensemble.seed 9 --out ens_cut --resume");
  CHECK(other.status == 2);
  CHECK_THAT(other.out, Catch::Contains("--resume") && Catch::Contains("another plan"));
  std::system("rm -rf ens_full ens_cut");
}

TEST_CASE("ensemble: SIGINT stops cleanly with what is done written, then --resume completes",
          "[app][ensemble]") {
  std::system("rm -rf ens_int ens_ref");
  const std::string big =
      " --road.profile iso8608 --vehicle.start -100 --ensemble.profiles 400 --threads 2";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(VBI_EXECUTABLE, VBI_EXECUTABLE, "ensemble", "--road.profile", "iso8608",
          "--vehicle.start", "-100", "--ensemble.profiles", "400", "--threads", "2", "--out",
          "ens_int", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  if (code == 0) {
    WARN("the ensemble finished before the interrupt arrived; nothing to check");
    std::system("rm -rf ens_int");
    return;
  }
  CHECK(code == 130);
  const long done = count_lines(slurp("ens_int/samples.csv")) - 1;
  CHECK(done > 0);
  CHECK(done < 2400);
  CHECK(count_lines(slurp("ens_int/journal.jsonl")) == done);
  const Result resumed = run("ensemble" + big + " --out ens_int --resume");
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out,
             Catch::Contains(std::to_string(2400 - done) + " of 2400 samples to run (resumed)"));
  CHECK(count_lines(slurp("ens_int/samples.csv")) == 2401);
  std::system("rm -rf ens_int");
}

TEST_CASE("ensemble: bad plans are one clear line naming the key or the folder",
          "[app][ensemble]") {
  const char* cases[][2] = {
      {"--ensemble.profiles 0", "ensemble.profiles"},
      {"--ensemble.profiles -3", "ensemble.profiles"},
      {"--ensemble.damping_ratios 0,1.2", "ensemble.damping_ratios"},
      {"--ensemble.damping_ratios 0.03", "ensemble.damping_ratios"},
      {"--ensemble.damping_ratios ''", "ensemble.damping_ratios"},
      {"--ensemble.vehicles moving_force", "ensemble.vehicles"},
      {"--ensemble.signals wheel_spin", "ensemble.signals"},
      {"--ensemble.noise -1", "ensemble.noise"},
      {"--ensemble.speeds 0", "ensemble.speeds"},
      {"--resume --out no_such_ensemble_folder", "--resume"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const Result r = run(std::string("ensemble ") + c[0]);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(c[1]));
    CHECK(count_lines(r.out) == 1);
  }
}

TEST_CASE("ensemble: a failing sample is recorded and the ensemble goes on, histories on request",
          "[app][ensemble]") {
  std::system("rm -rf ens_fail");
  // A speed scatter of 3 m/s about 2 m/s draws a non-positive speed for some samples.
  const Result r =
      run("ensemble --road.profile iso8608 --vehicle.start -5 --ensemble.damping_ratios 0,0.05"
          " --ensemble.profiles 6 --ensemble.speeds 2 --ensemble.speed_scatter 3"
          " --ensemble.keep_histories true --out ens_fail");
  REQUIRE(r.status == 0);
  const std::string samples = slurp("ens_fail/samples.csv");
  CHECK_THAT(samples, Catch::Contains(",ok,") && Catch::Contains(",failed,") &&
                          Catch::Contains("speed <= 0"));
  CHECK_THAT(slurp("ens_fail/summary.json"), Catch::Contains("\"n_samples_failed\""));
  // The first sample that succeeded has its history kept.
  std::istringstream lines(samples);
  std::string line;
  std::getline(lines, line);
  std::string ok_index;
  while (std::getline(lines, line))
    if (line.find(",ok,") != std::string::npos) {
      ok_index = line.substr(0, line.find(','));
      break;
    }
  REQUIRE_FALSE(ok_index.empty());
  CHECK_THAT(slurp("ens_fail/histories/sample_" + ok_index + ".csv"),
             Catch::StartsWith("t,x_front,"));
  std::system("rm -rf ens_fail");
}
