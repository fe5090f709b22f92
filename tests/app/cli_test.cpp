// The `vbi` executable as a user runs it: exit codes, stdout, the one-line error messages.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../support/run_vbi.hpp"

using Result = vbi::test::CommandResult;
using vbi::test::read_file;
using vbi::test::run_vbi;

TEST_CASE("vbi modes prints the CSV of the seed bridge", "[app]") {
  const Result r = run_vbi("modes --count 3");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::StartsWith("mode,frequency_hz\n1,5.6552"));
  const Result two = run_vbi("modes --bridge.spans=15,15 --count 1");
  CHECK_THAT(two.out, Catch::Contains("1,5.6552"));
}

TEST_CASE("vbi --help and --version", "[app]") {
  CHECK(run_vbi("--version").out.find("vbi ") == 0);
  const Result help = run_vbi("modes --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("bridge.youngs_modulus") && Catch::Contains("[Pa]"));
}

TEST_CASE("vbi: bad input is one clear line and a non-zero exit", "[app]") {
  const char* cases[][2] = {
      {"modes --bridge.spans -15", "bridge.spans"},
      {"modes --bridge.elements_per_span 0", "bridge.elements_per_span"},
      {"modes --bridge.youngs_modulus abc", "bridge.youngs_modulus"},
      {"modes --bridge.colour red", "bridge.colour"},
      {"modes --bridge.damage 9:6:0.5", "bridge.damage"},
      {"modes --bridge.damage 10:20:0.5", "bridge.damage"},
      {"modes --bridge.damping_ratio 1", "bridge.damping_ratio"},
      {"modes --bridge.damping_modes 2,2", "bridge.damping_modes"},
      {"modes --config /no/such/file.ini", "--config"},
      {"modes --count 0", "--count"},
      {"fly", "command"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const Result r = run_vbi(c[0]);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(c[1]));
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  }
}

TEST_CASE("vbi run writes history.csv and run.json", "[app]") {
  const std::string out = "cli_test_run_out";
  std::system(("rm -rf " + out).c_str());
  const Result r = run_vbi("run --vehicle.model moving_force --solver.integrator ida --out " + out);
  REQUIRE(r.status == 0);
  const std::string history = read_file(out + "/history.csv");
  CHECK_THAT(history,
             Catch::StartsWith("t,x_front,bridge_mid_disp,bridge_mid_acc,bridge_quarter_disp,"
                               "bridge_quarter_acc\n0,0,0,0,0,0\n0.001,0.02,"));
  CHECK(std::count(history.begin(), history.end(), '\n') == 752);  // header + t = 0 .. 0.75 s
  const std::string manifest = read_file(out + "/run.json");
  CHECK_THAT(manifest, Catch::Contains("\"ida_steps\"") &&
                           Catch::Contains("\"rayleigh_alpha_per_s\"") &&
                           Catch::Contains("\"vehicle.model\": \"moving_force\"") &&
                           Catch::Contains("\"wall_time_s\""));
  // Default: the seed study's half car, every column of docs/interface.md.
  const Result half = run_vbi("run --out " + out);
  REQUIRE(half.status == 0);
  CHECK_THAT(
      read_file(out + "/history.csv"),
      Catch::StartsWith(
          "t,x_front,bridge_mid_disp,bridge_mid_acc,bridge_quarter_disp,bridge_quarter_acc,"
          "body_disp,body_acc,body_pitch_acc,"
          "axle1_disp,axle1_acc,axle2_disp,axle2_acc,contact1_force,contact2_force,road1,road2\n"));
  std::system(("rm -rf " + out).c_str());
}

TEST_CASE("vbi run: bad solver and vehicle input is one clear line, and no output is written",
          "[app]") {
  const std::string out = "cli_test_bad_out";
  std::system(("rm -rf " + out).c_str());
  const char* cases[][2] = {
      {"--solver.dt 0", "solver.dt"},
      {"--solver.dt -0.001", "solver.dt"},
      {"--solver.theta 1.2", "solver.theta"},
      {"--solver.integrator newmark --solver.newmark_gamma 0.3", "solver.newmark_gamma"},
      {"--solver.integrator newmark --solver.newmark_beta -1", "solver.newmark_beta"},
      {"--solver.integrator newmark --solver.newmark_beta 0.1666666667 --solver.dt 0.01",
       "solver.dt"},
      // Explicit Newmark with a stiff tyre: stable for the bridge's highest mode (11.5 kHz) but
      // not for the tyre's (20 kHz); it used to write 1e275 m/s^2 and exit 0 (issue 16).
      {"--solver.integrator newmark --solver.newmark_beta 0 --solver.dt 2.7e-5 "
       "--vehicle.tyre_stiffness 3.5e12",
       "solver.dt"},
      {"--solver.integrator ida --solver.rtol 0", "solver.rtol"},
      // The explicit central difference at the default 1 ms, far above 2/omega_max.
      {"--solver.integrator central_difference", "solver.dt"},
      {"--solver.integrator generalized_alpha --solver.rho_inf 1.5", "solver.rho_inf"},
      {"--solver.integrator hht --solver.hht_alpha -0.5", "solver.hht_alpha"},
      {"--solver.integrator hht --solver.hht_alpha 0.1", "solver.hht_alpha"},
      {"--solver.integrator bathe --solver.bathe_gamma 1", "solver.bathe_gamma"},
      {"--solver.integrator bathe --solver.bathe_gamma 0", "solver.bathe_gamma"},
      {"--solver.integrator euler", "solver.integrator"},
      {"--solver.end soon", "solver.end"},
      {"--vehicle.model bicycle", "vehicle.model"},
      {"--vehicle.axle_mass 700,700,700", "vehicle.axle_mass"},
      {"--vehicle.body_mass -5", "vehicle.body_mass"},
      {"--vehicle.tyre_stiffness 0", "vehicle.tyre_stiffness"},
      {"--vehicle.axle_spacing 0", "vehicle.axle_spacing"},
      {"--vehicle.axle_offsets 2,3", "vehicle.axle_offsets"},
      {"--vehicle.start 25", "vehicle.start"},
      {"--vehicle.model moving_force --vehicle.start 5", "vehicle.start"},
      {"--vehicle.acceleration -10", "vehicle.acceleration"},
      {"--vehicle.acceleration -9 --solver.end 3", "vehicle.acceleration"},
      {"--vehicle.acceleration 1 --output.psd axle_difference", "vehicle.acceleration"},
      {"--vehicle.speed 0", "vehicle.speed"},
      {"--road.profile bumpy", "road.profile"},
      {"--solver.dt 0.5 --output.psd axle1_acc", "solver.dt"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const Result r = run_vbi(std::string("run ") + c[0] + " --out " + out);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(c[1]));
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
    CHECK(read_file(out + "/history.csv").empty());
  }
  // Linear acceleration is allowed within its limit: sqrt(12)/omega_max = 4.79e-5 s here (the
  // highest FE mode of 0.75 m elements is at 11.5 kHz).
  CHECK(run_vbi("run --vehicle.model moving_force --solver.integrator newmark "
                "--solver.newmark_beta 0.1666666667 "
                "--solver.dt 4e-5 --out " +
                out)
            .status == 0);
  std::system(("rm -rf " + out).c_str());
}

TEST_CASE("vbi run: a road file that does not cover the vehicle's path is a clear error", "[app]") {
  {
    std::FILE* f = std::fopen("short_road.csv", "w");
    std::fputs("x_m,elevation_m\n-3,0\n0,0.001\n25,0\n", f);
    std::fclose(f);
  }
  // The half car's rear axle starts 5.5 m behind the front one, at x = -5.5 m: off this road.
  const Result r =
      run_vbi("run --road.profile file --road.file short_road.csv --out cli_short_out");
  CHECK(r.status == 2);
  CHECK_THAT(r.out, Catch::Contains("road.file"));
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  CHECK(run_vbi("run --road.profile file --road.file short_road.csv --vehicle.model quarter_car "
                "--out cli_short_out")
            .status == 0);
  std::remove("short_road.csv");
  std::system("rm -rf cli_short_out");
}

TEST_CASE("vbi run --output.psd writes psd.csv and the band powers, a bad signal writes nothing",
          "[app]") {
  const std::string out = "cli_psd_out";
  std::system(("rm -rf " + out).c_str());
  const Result r = run_vbi(
      "run --road.profile iso8608 --vehicle.start -20 --output.psd "
      "axle1_acc,axle_difference,bridge_mid_acc --out " +
      out);
  REQUIRE(r.status == 0);
  const std::string psd = read_file(out + "/psd.csv");
  CHECK_THAT(psd, Catch::StartsWith("frequency_hz,axle1_acc,axle_difference,bridge_mid_acc\n0,"));
  // 4096-point grid at 1 kHz up to psd.max_frequency = 60 Hz: bins 0 .. 245.
  CHECK(std::count(psd.begin(), psd.end(), '\n') == 1 + 246);
  CHECK_THAT(read_file(out + "/run.json"),
             Catch::Contains("\"psd_band_power\"") && Catch::Contains("\"f_low_hz\": 4.655"));
  std::system(("rm -rf " + out).c_str());
  const Result bad =
      run_vbi("run --vehicle.model quarter_car --output.psd axle_difference --out " + out);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.out, Catch::Contains("output.psd") && Catch::Contains("axle_difference"));
  CHECK(read_file(out + "/history.csv").empty());
  std::system(("rm -rf " + out).c_str());
}

// Silent acceptance found by the reliability audit (issue 16): each was exit 0 with the defaults.
TEST_CASE("vbi: stray words, unreadable config paths and unwritable output are errors", "[app]") {
  const char* cases[][2] = {
      {"run my.ini --out cli_stray", "'my.ini': unexpected word"},
      {"run --out cli_stray extra", "'extra': unexpected word"},
      {"run --config . --out cli_stray", "is not a regular file"},
      {"run --config /dev/zero --out cli_stray", "is not a regular file"},
      {"run --config no_such.ini --out cli_stray", "cannot open the file"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const vbi::test::CommandResult r = run_vbi(c[0]);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(c[1]));
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
    CHECK(read_file("cli_stray/history.csv").empty());
  }
  // Output that cannot be written is not a success.
  CHECK(run_vbi("modes > /dev/full").status == 2);
  CHECK(run_vbi("--version > /dev/full").status == 2);
  CHECK(run_vbi("modes > /dev/null").status == 0);
  std::system("rm -rf cli_stray");
}

TEST_CASE("vbi ensemble: every sample failed is a numerical failure, with the samples written",
          "[app][ensemble]") {
  std::system("rm -rf ens_all_failed");
  // IDA cannot meet a relative tolerance of 1e-300: every sample fails the same way.
  const vbi::test::CommandResult r = run_vbi(
      "ensemble --road.profile iso8608 --vehicle.start -1 --ensemble.damping_ratios 0,0.05 "
      "--ensemble.profiles 2 "
      "--solver.integrator ida --solver.rtol 1e-300 --solver.atol 1e-300 --out ens_all_failed");
  CHECK(r.status == 3);
  CHECK_THAT(r.out, Catch::Contains("every sample failed"));
  CHECK_THAT(read_file("ens_all_failed/samples.csv"), Catch::Contains(",failed,"));
  std::system("rm -rf ens_all_failed");
}

// Unbounded inputs (issue 16): refused before anything is built, with the estimate.
TEST_CASE("vbi: sizes are checked before they are cast or allocated", "[app]") {
  const char* cases[][2] = {
      {"run --bridge.elements_per_span 4294967316", "must be at most 2147483647"},
      {"run --solver.end 1e308", "solver.end"},
      {"run --bridge.elements_per_span 10000000", "GiB"},
      {"run --solver.dt 1e-6 --solver.end 1000 --max-memory 1", "solver.dt"},
      {"ensemble --ensemble.profiles 100000000000", "ensemble.profiles"},
      {"run --max-memory -1", "--max-memory"},
      // 4e5 DOFs fit in memory, but the crossing would take ~100 s.
      {"run --bridge.elements_per_span 200000 --solver.dt 1e-4 --max-time 60", "--max-time"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const vbi::test::CommandResult r = run_vbi(std::string(c[0]) + " --out cli_sizes");
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(c[1]));
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  }
  CHECK(run_vbi("modes --count 3000000000").status == 2);
  // The message carries the estimate and the limit.
  const vbi::test::CommandResult big = run_vbi("run --bridge.elements_per_span 10000000");
  CHECK_THAT(big.out, Catch::Contains("2e+07 bridge DOFs") && Catch::Contains("--max-memory"));
  std::system("rm -rf cli_sizes");
}

TEST_CASE("vbi run: outputs are written whole, under names no other writer uses", "[app]") {
  std::system("rm -rf cli_atomic");
  REQUIRE(run_vbi("run --vehicle.model quarter_car --out cli_atomic").status == 0);
  std::system("ls cli_atomic > cli_atomic_listing.txt");
  const std::string listing = read_file("cli_atomic_listing.txt");
  CHECK_THAT(listing, Catch::Contains("history.csv") && !Catch::Contains("partial"));
  std::system("rm -f cli_atomic_listing.txt");
  std::system("rm -rf cli_atomic");
}
