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
#include "vbi/io/history_store.hpp"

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
  CHECK(slurp("ens_t1/spectra.csv") == slurp("ens_t2/spectra.csv"));
  CHECK(slurp("ens_t1/power.csv") == slurp("ens_t2/power.csv"));
  CHECK(slurp("ens_t1/answer.md") == slurp("ens_t2/answer.md"));
  CHECK(slurp("ens_t1/answer.csv") == slurp("ens_t2/answer.csv"));
  CHECK_THAT(slurp("ens_t1/summary.json"), Catch::Contains("\"effect_size_ci\"") &&
                                               Catch::Contains("\"paired_fraction_increase\"") &&
                                               Catch::Contains("\"crossings_needed\"") &&
                                               Catch::Contains("\"verdict\"") &&
                                               Catch::Contains("\"false_detection\": 0.05"));
  CHECK_THAT(slurp("ens_t1/answer.csv"), Catch::StartsWith("indicator,"));
  CHECK_THAT(one, Catch::StartsWith("index,group,condition,condition_value,replicate,"
                                    "vehicle.model,road.class,vehicle.speed,vehicle,road_class,"
                                    "road_seed,speed_nominal,speed_driven,study_seed,"
                                    "scattered_vehicle.speed,axle1_acc_band_power"));
  CHECK_THAT(slurp("ens_t1/samples.units.json"), Catch::Contains("\"speed_driven\""));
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
  // Interrupted once its first chunk is stored: its handlers are installed by then (a fixed delay
  // can end before a sanitized build on a loaded machine has started its samples).
  for (int wait = 0; wait < 6000 && count_lines(slurp("ens_int/journal.jsonl")) == 0; ++wait)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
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
    // (On an ISO 8608 road: the default 20 replicates of a smooth road are refused first.)
    const Result r = run(std::string("ensemble --road.profile iso8608 ") + c[0]);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(c[1]));
    CHECK(count_lines(r.out) == 1);
  }
}

TEST_CASE("ensemble: a failing sample is recorded and the ensemble goes on, histories on request",
          "[app][ensemble]") {
  std::system("rm -rf ens_fail");
  // A speed scatter of 3 m/s about 2 m/s draws a non-positive speed for some samples (and at
  // 2 m/s the axle's 7.5 s on the bridge needs a DFT longer than the default 4096 samples).
  const Result r =
      run("ensemble --road.profile iso8608 --vehicle.start -5 --ensemble.damping_ratios 0,0.05"
          " --ensemble.profiles 6 --ensemble.speeds 2 --ensemble.speed_scatter 3 --psd.n_fft 16384"
          " --ensemble.keep_histories true --out ens_fail");
  REQUIRE(r.status == 0);
  const std::string samples = slurp("ens_fail/samples.csv");
  CHECK_THAT(samples, Catch::Contains(",ok,") && Catch::Contains(",failed,") &&
                          Catch::Contains("vehicle.speed = ") && Catch::Contains("must be > 0"));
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
  const vbi::HistoryTable kept = vbi::read_history("ens_fail", std::stoul(ok_index));
  CHECK(kept.columns().at(0) == "t");
  CHECK(kept.columns().at(1) == "x_front");
  CHECK(kept.n_rows() > 0);
  std::system("rm -rf ens_fail");
}

namespace {

/// Frequency [Hz] of the largest value of column `column` of a CSV (header first) whose first
/// column is frequency_hz, searched from `f_min` up; with `prefix`, only the rows that start with
/// it, their fields counted after it (spectra.csv: "group,condition,signal,").
double peak_frequency(const std::string& csv, std::size_t column, double f_min,
                      const std::string& prefix = "") {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  double best = -1, f_best = 0;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<double> fields;
    std::istringstream row(line.substr(prefix.size()));
    std::string field;
    while (std::getline(row, field, ',')) fields.push_back(std::stod(field));
    if (fields[0] >= f_min && fields[column] > best) best = fields[column], f_best = fields[0];
  }
  return f_best;
}

}  // namespace

// The PSD-label bug of the first ensemble (issue 9): a window longer than psd.n_fft was
// transformed at its own length but written on the n_fft grid, so at 2 m/s the quarter car's axle
// peak (~7.6 Hz) was labelled 13.9 Hz. There is one spectral path now: the ensemble refuses the
// plan naming psd.n_fft, and with a DFT long enough its peak sits where `vbi run` finds it.
TEST_CASE("ensemble: PSD labels are the frequencies vbi run finds (2 m/s, long windows)",
          "[app][ensemble]") {
  std::system("rm -rf ens_slow run_slow");
  const std::string slow =
      " --vehicle.model quarter_car --vehicle.speed 2 --road.profile iso8608 --vehicle.start -5";
  const Result refused = run("ensemble" + slow +
                             " --ensemble.damping_ratios 0,0.05 --ensemble.profiles 2 --out "
                             "ens_slow");
  CHECK(refused.status == 2);
  CHECK_THAT(refused.out, Catch::Contains("psd.n_fft") && Catch::Contains("7501 samples"));
  REQUIRE(run("ensemble" + slow +
              " --psd.n_fft 8192 --ensemble.damping_ratios 0,0.05 --ensemble.profiles 2"
              " --ensemble.signals axle1_acc --out ens_slow")
              .status == 0);
  REQUIRE(run("run" + slow + " --psd.n_fft 8192 --output.psd axle1_acc --out run_slow").status ==
          0);
  // The first group's mean PSD at the first level; the run's only signal. Above 3 Hz (the body's
  // bounce is lower) the largest peak is the axle's.
  const double f_run = peak_frequency(slurp("run_slow/psd.csv"), 1, 3.0);
  const double f_ensemble =
      peak_frequency(slurp("ens_slow/spectra.csv"), 1, 3.0, "0,0,axle1_acc,");
  const double bin = 1.0 / (8192 * 1e-3);  // [Hz]
  INFO("vbi run peak " << f_run << " Hz, ensemble peak " << f_ensemble << " Hz");
  CHECK(f_run > 6.0);
  CHECK(f_run < 10.0);
  CHECK(std::abs(f_ensemble - f_run) <= bin);
  std::system("rm -rf ens_slow run_slow");
}

// A results folder that cannot be misread (issue 16): each of these crashed, resumed another
// plan's rows, or redid every sample after a cut line.
TEST_CASE("ensemble --resume: damaged plan.json and journal lines are refused or skipped",
          "[app][ensemble]") {
  std::system("rm -rf ens_tamper ens_ref");
  REQUIRE(run("ensemble" + plan + " --out ens_ref").status == 0);
  const std::string reference = slurp("ens_ref/samples.csv");
  const auto fresh_copy = [] {
    std::system("rm -rf ens_tamper && cp -r ens_ref ens_tamper && rm ens_tamper/samples.csv");
  };
  // An empty or garbage plan.json is no plan.
  for (const char* content : {"", "garbage", "[]"}) {
    fresh_copy();
    std::ofstream("ens_tamper/plan.json") << content;
    const Result r = run("ensemble" + plan + " --out ens_tamper --resume");
    INFO("plan.json: '" << content << "'");
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains("plan.json is not a valid plan"));
  }
  // Tampered lines ({}, an index past the plan, a spectra reference edited to another sample's
  // row: its checksum fails, a duplicate) are skipped and those samples run again; a line cut
  // mid-way is cut back. The result equals the uninterrupted run.
  fresh_copy();
  std::system(
      "head -n 5 ens_ref/journal.jsonl > ens_tamper/journal.jsonl && "
      "echo '{}' >> ens_tamper/journal.jsonl && "
      "echo '{\"index\":99999,\"status\":\"ok\",\"message\":\"\",\"speed\":20,"
      "\"indicators\":[1,1,1,1],\"draws\":[20],\"psd\":[[],[]]}' >> ens_tamper/journal.jsonl && "
      "sed -n 6p ens_ref/journal.jsonl | sed 's/,[0-9]*\\],\"crc32\"/,0],\"crc32\"/' >> "
      "ens_tamper/journal.jsonl && "
      "head -n 2 ens_ref/journal.jsonl >> ens_tamper/journal.jsonl && "
      "sed -n 7p ens_ref/journal.jsonl | head -c 40 >> ens_tamper/journal.jsonl");
  const Result resumed = run("ensemble" + plan + " --out ens_tamper --resume");
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out, Catch::Contains("3 of 8 samples to run (resumed)"));
  CHECK(slurp("ens_tamper/samples.csv") == reference);
  std::system("rm -rf ens_tamper ens_ref");
}

TEST_CASE("ensemble: one writer per folder, and a new plan leaves nothing of the old one",
          "[app][ensemble]") {
  std::system("rm -rf ens_lock");
  REQUIRE(run("ensemble" + plan +
              " --ensemble.signals axle1_acc,axle_difference,body_acc"
              " --out ens_lock")
              .status == 0);
  CHECK_THAT(slurp("ens_lock/spectra.csv"), Catch::Contains(",body_acc,"));
  // A second plan into the same folder (--overwrite): nothing of the old one (its body_acc rows)
  // stays.
  REQUIRE(run("ensemble" + plan + " --overwrite --out ens_lock").status == 0);
  CHECK_THAT(slurp("ens_lock/spectra.csv"), !Catch::Contains(",body_acc,"));
  // While a process holds the folder, another is refused.
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(VBI_EXECUTABLE, VBI_EXECUTABLE, "ensemble", "--road.profile", "iso8608",
          "--vehicle.start", "-100", "--ensemble.profiles", "400", "--threads", "1",
          "--overwrite", "--out", "ens_lock", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const Result second = run("ensemble" + plan + " --overwrite --out ens_lock");
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(second.status == 2);
  CHECK_THAT(second.out, Catch::Contains("another vbi is writing to this folder"));
  std::system("rm -rf ens_lock");
}
