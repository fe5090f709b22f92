// Study answers you can trust (issue 30): a design that cannot answer is refused before it runs,
// in one line naming the key, the value and what to set; and finished work is never lost: a
// folder holding a study or a run is refused (every byte left as it was) unless --resume or
// --overwrite says what to do with it.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "../support/run_vbi.hpp"
#include "vbi/io/folder_lock.hpp"

namespace {

namespace fs = std::filesystem;
using Result = vbi::test::CommandResult;

Result run(const std::string& args) { return vbi::test::run_vbi(args); }

long count_lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

/// Every file under `folder` (hidden ones too, .vbi.lock) with its bytes.
std::map<std::string, std::string> snapshot(const std::string& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    files[fs::relative(e.path(), folder).string()] =
        e.is_regular_file() ? vbi::test::read_file(e.path().string()) : std::string("<dir>");
  return files;
}

/// A small study: 2 damping levels x 2 replicates on an ISO 8608 road (4 samples).
const std::string iso =
    " --road.profile iso8608 --vehicle.start -20 --ensemble.damping_ratios 0,0.05"
    " --ensemble.signals axle1_acc";
const std::string small = iso + " --ensemble.profiles 2";
/// The same on a smooth road, one replicate (a deterministic grid).
const std::string smooth =
    " --road.profile smooth --vehicle.start -20 --ensemble.damping_ratios 0,0.05"
    " --ensemble.signals axle1_acc";

void check_refused(const std::string& args, const std::vector<std::string>& parts) {
  INFO("vbi " << args);
  const Result r = run(args);
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK(count_lines(r.out) == 1);
  CHECK_THAT(r.out, Catch::StartsWith("vbi: error: "));
  for (const std::string& p : parts) CHECK_THAT(r.out, Catch::Contains(p));
}

}  // namespace

TEST_CASE("study design: an axis, condition or draw over a key without effect is refused",
          "[app][study][design]") {
  std::system("rm -rf design_refused");
  const std::string out = " --ensemble.profiles 1 --out design_refused";
  // Noise on a kind of sensor that no cell records would do nothing.
  check_refused("study" + smooth + " --study.noise.strain 1e-6" + out,
                {"study.noise.strain: no recorded column is of kind 'strain'",
                 "the recorded kinds: acc, disp, force", "add such a sensor or remove the entry"});
  check_refused("study" + smooth + " --study.axis.road.class 'A | B'" + out,
                {"study.axis.road.class = 'A | B': road.class has no effect on a smooth road "
                 "(road.profile = smooth); set road.profile = iso8608 or remove the axis"});
  check_refused("study" + smooth + " --study.axis.road.seed '1 | 2'" + out,
                {"study.axis.road.seed", "road.seed has no effect on a smooth road",
                 "set road.profile = iso8608"});
  check_refused("study" + smooth + " --study.draw.road.psd_level 'uniform(1e-6, 2e-6)'" + out,
                {"study.draw.road.psd_level", "road.psd_level has no effect on a smooth road",
                 "or remove the draw"});
  check_refused("study" + smooth + " --study.axis.road.dx '0.05 | 0.1'" + out,
                {"study.axis.road.dx", "set road.profile = iso8608 or file"});
  check_refused("study" + smooth + " --study.scatter.road.footprint 'uniform(0, 0.1)'" + out,
                {"study.scatter.road.footprint", "or remove the scatter"});
  check_refused("study" + smooth + " --study.condition road.class --study.levels 'A | C'" + out,
                {"study.condition = 'road.class': road.class has no effect on a smooth road",
                 "or choose another condition"});
  // On an ISO 8608 road: the file's key, and the class where road.psd_level fixes the level.
  check_refused("study" + iso + " --study.axis.road.file 'a.csv | b.csv'" + out,
                {"study.axis.road.file", "road.file has no effect on an ISO 8608 road "
                                         "(road.profile = iso8608); set road.profile = file"});
  check_refused("study" + iso + " --road.psd_level 1e-6 --study.axis.road.class 'A | B'" + out,
                {"study.axis.road.class", "road.psd_level = 1e-06 fixes the level"});
  // Traffic keys without further vehicles.
  check_refused("study" + iso + " --traffic.count 0 --study.axis.traffic.speeds '15 | 20'" + out,
                {"study.axis.traffic.speeds", "has no effect without further vehicles "
                                              "(traffic.count = 0); set traffic.count >= 1"});
  check_refused("study" + iso +
                    " --traffic.count 0 --study.draw.traffic.headway 'uniform(30, 40)'" + out,
                {"study.draw.traffic.headway", "without further vehicles"});
  // A moving force's load on a vehicle.
  check_refused("study" + iso + " --study.axis.vehicle.force '1e4 | 2e4'" + out,
                {"study.axis.vehicle.force", "has no effect on a vehicle (vehicle.model = "});
  CHECK_FALSE(fs::exists("design_refused"));
}

TEST_CASE("study design: the valid neighbours of the refused designs run",
          "[app][study][design]") {
  std::system("rm -rf design_ok");
  // The class axis on an ISO 8608 road.
  const Result classes =
      run("study" + iso + " --ensemble.profiles 1 --study.axis.road.class 'A | B' --out "
                            "design_ok");
  INFO(classes.out);
  CHECK(classes.status == 0);
  // A traffic key whose axis brings the further vehicle (no traffic.count = 0).
  const Result traffic = run("study" + iso +
                             " --ensemble.profiles 1 --traffic.headway 40"
                             " --study.axis.traffic.speeds '15 | 20' --overwrite --out design_ok");
  INFO(traffic.out);
  CHECK(traffic.status == 0);
  // A draw of traffic.count decides whether the drawn headway has an effect: not refused.
  const Result drawn = run("study" + iso +
                           " --ensemble.profiles 1 --traffic.count 0 --study.draw.traffic.count "
                           "'uniform(0, 2)' --study.draw.traffic.headway 'uniform(30, 40)' "
                           "--overwrite --out design_ok");
  INFO(drawn.out);
  CHECK_THAT(drawn.out, !Catch::Contains("has no effect"));
  std::system("rm -rf design_ok");
}

TEST_CASE("study design: replicates that nothing random tells apart are refused",
          "[app][study][design]") {
  std::system("rm -rf design_rep");
  const std::string message =
      "every replicate would be identical: nothing random varies between them (a smooth road, "
      "no draws, no noise)";
  check_refused("study" + smooth + " --study.replicates 3 --out design_rep",
                {"study.replicates = '3': " + message, "set study.replicates = 1"});
  // The shorthand's default (ensemble.profiles = 20) is named as such.
  check_refused("study" + smooth + " --out design_rep",
                {"ensemble.profiles = '20': " + message, "set ensemble.profiles = 1"});
  CHECK_FALSE(fs::exists("design_rep"));
  // A deterministic grid of one replicate runs; so do replicates told apart by noise or a draw.
  for (const char* extra : {" --study.replicates 1", " --study.replicates 2 --ensemble.noise 0.01",
                            " --study.replicates 2 --ensemble.speed_scatter 0.5",
                            " --study.replicates 2 --study.noise_density.acc 1e-3"}) {
    INFO(extra);
    const Result r = run("study" + smooth + extra + " --overwrite --out design_rep");
    INFO(r.out);
    CHECK(r.status == 0);
  }
  std::system("rm -rf design_rep");
}

TEST_CASE("study folders: a study is never replaced without --overwrite, every byte kept",
          "[app][study][folders]") {
  std::system("rm -rf keep_study keep_run keep_merge keep_p1 keep_p2");
  REQUIRE(run("study" + small + " --out keep_study").status == 0);
  const auto before = snapshot("keep_study");
  REQUIRE(before.count("journal.jsonl"));
  // The same plan again, another plan, and vbi run: refused, naming the folder and the ways out.
  for (const std::string& args :
       {"study" + small + " --out keep_study", "study" + small + " --ensemble.seed 7 --out keep_study",
        "ensemble" + small + " --out keep_study"}) {
    check_refused(args, {"--out = 'keep_study': holds a study (", "4 samples done",
                         "--resume", "--overwrite", "another --out"});
    CHECK(snapshot("keep_study") == before);
  }
  check_refused("run --out keep_study",
                {"--out = 'keep_study': holds a study", "vbi run does not write into a study's "
                                                        "folder: choose another --out"});
  CHECK(snapshot("keep_study") == before);
  // --resume and --overwrite together is no answer.
  check_refused("study" + small + " --resume --overwrite --out keep_study", {"--overwrite"});
  CHECK(snapshot("keep_study") == before);
  // --resume of the same plan: nothing to run, nothing lost; --overwrite starts anew.
  const Result resumed = run("study" + small + " --resume --out keep_study");
  CHECK(resumed.status == 0);
  const Result replaced = run("study" + small + " --ensemble.seed 7 --overwrite --out keep_study");
  CHECK(replaced.status == 0);
  CHECK_THAT(vbi::test::read_file("keep_study/keys.json"), Catch::Contains("\"ensemble.seed\""));

  // A run's folder: refused by vbi study (with --overwrite too) and --resume, no lock left.
  REQUIRE(run("run --vehicle.start -20 --out keep_run").status == 0);
  const auto run_files = snapshot("keep_run");
  REQUIRE(run_files.count("run.json"));
  check_refused("study" + small + " --out keep_run",
                {"--out = 'keep_run': holds the outputs of vbi run (", "run.json",
                 "vbi study does not write beside them: choose another --out"});
  check_refused("study" + small + " --overwrite --out keep_run", {"holds the outputs of vbi run"});
  check_refused("study" + small + " --resume --out keep_run", {"--resume", "holds no plan.json"});
  CHECK(snapshot("keep_run") == run_files);
  // A run over an older run's outputs is as before.
  CHECK(run("run --vehicle.start -20 --out keep_run").status == 0);

  // vbi merge --out: an existing study folder (a merge's too) only with --overwrite.
  REQUIRE(run("study" + small + " --part 1/2 --out keep_p1").status == 0);
  REQUIRE(run("study" + small + " --part 2/2 --out keep_p2").status == 0);
  REQUIRE(run("merge --out keep_merge keep_p1 keep_p2").status == 0);
  const auto merged = snapshot("keep_merge");
  check_refused("merge --out keep_merge keep_p1 keep_p2",
                {"--out = 'keep_merge': holds a study", "replace it with --overwrite"});
  CHECK(snapshot("keep_merge") == merged);
  // (The run took the folder's lock, so keep_run holds a .vbi.lock of its own.)
  const auto run_folder = snapshot("keep_run");
  check_refused("merge --out keep_run keep_p1 keep_p2", {"holds the outputs of vbi run"});
  CHECK(snapshot("keep_run") == run_folder);
  const Result again = run("merge --overwrite --out keep_merge keep_p1 keep_p2");
  CHECK(again.status == 0);
  CHECK(vbi::test::read_file("keep_merge/samples.csv") == merged.at("samples.csv"));
  std::system("rm -rf keep_study keep_run keep_merge keep_p1 keep_p2");
}

TEST_CASE("study folders: each command has a default folder of its own",
          "[app][study][folders]") {
  std::system("rm -rf default_cwd && mkdir default_cwd");
  const std::string vbi = std::string("cd default_cwd && ") + VBI_EXECUTABLE;
  CHECK(std::system((vbi + " run --vehicle.start -20 2>/dev/null").c_str()) == 0);
  CHECK(fs::exists("default_cwd/out/run/history.csv"));
  CHECK(fs::exists("default_cwd/out/run/run.json"));
  CHECK(std::system((vbi + " study" + small + " 2>/dev/null").c_str()) == 0);
  CHECK(fs::exists("default_cwd/out/study/samples.csv"));
  CHECK_FALSE(fs::exists("default_cwd/out/history.csv"));
  // The run and the study live side by side: each can run again (a run over a run).
  CHECK(std::system((vbi + " run --vehicle.start -20 2>/dev/null").c_str()) == 0);
  std::system("rm -rf default_cwd");
}

TEST_CASE("study folders: a journal that is a directory is refused, not read forever",
          "[app][study][folder]") {
  std::system("rm -rf journal_dir");
  REQUIRE(run("study" + small + " --out journal_dir").status == 0);
  fs::remove("journal_dir/journal.jsonl");
  fs::create_directory("journal_dir/journal.jsonl");
  const Result r = run("study" + small + " --resume --out journal_dir");
  CHECK(r.status == 2);
  CHECK(count_lines(r.out) == 1);
  CHECK_THAT(r.out, Catch::Contains("journal.jsonl") &&
                        Catch::Contains("is not a regular file: not a journal vbi wrote"));
}

TEST_CASE("study: an empty --indices selects nothing and is refused", "[app][study]") {
  const Result r = vbi::test::run_vbi("study" + small + " --indices '' --out empty_indices");
  CHECK(r.status == 2);
  CHECK_THAT(r.out, Catch::Contains("--indices") && Catch::Contains("selects no sample"));
  CHECK_FALSE(fs::exists("empty_indices"));
}

TEST_CASE("folders: the next writer removes a killed writer temporaries, vbi run takes the lock",
          "[app][folder]") {
  // A run folder with the temporaries of a run killed while writing.
  std::system("rm -rf leftovers_run && mkdir -p leftovers_run");
  for (const char* name : {"history.csv.partial.4242.0", "run.json.partial.4242.3"})
    std::system(("touch leftovers_run/" + std::string(name)).c_str());
  std::system("touch leftovers_run/notes.partial.txt");  // not a temporary of vbi's: kept
  REQUIRE(run("run --vehicle.start -20 --out leftovers_run").status == 0);
  CHECK_FALSE(fs::exists("leftovers_run/history.csv.partial.4242.0"));
  CHECK_FALSE(fs::exists("leftovers_run/run.json.partial.4242.3"));
  CHECK(fs::exists("leftovers_run/notes.partial.txt"));
  CHECK(fs::exists("leftovers_run/history.csv"));

  // A study's folder, its spectra/ subfolder included, on --resume.
  std::system("rm -rf leftovers_study");
  REQUIRE(run("study" + small + " --out leftovers_study").status == 0);
  std::system("touch leftovers_study/summary.json.partial.77.1 "
              "leftovers_study/spectra/main.0.h5.partial.77.2");
  REQUIRE(run("study" + small + " --resume --out leftovers_study").status == 0);
  CHECK_FALSE(fs::exists("leftovers_study/summary.json.partial.77.1"));
  CHECK_FALSE(fs::exists("leftovers_study/spectra/main.0.h5.partial.77.2"));

  // A folder another vbi is writing (it holds the lock) refuses a run, leaving it as it was.
  std::system("rm -rf locked_run && mkdir -p locked_run");
  {
    const vbi::FolderLock held("locked_run");
    const Result r = run("run --vehicle.start -20 --out locked_run");
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains("another vbi is writing to this folder"));
    CHECK_FALSE(fs::exists("locked_run/history.csv"));
  }
}
