// The `vbi` executable as a user runs it: exit codes, stdout, the one-line error messages.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

struct Result {
  int status;
  std::string out;
};

/// Runs `vbi ARGS` through the shell, capturing stdout and stderr together.
Result run_vbi(const std::string& args) {
  const std::string command = std::string(VBI_EXECUTABLE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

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
