#pragma once
// The `vbi` executable as a user runs it, for command-line tests (test support only).
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace vbi::test {

struct CommandResult {
  int status;       ///< exit status (-1 if killed)
  std::string out;  ///< stdout and stderr together
};

/// Runs `vbi ARGS` through the shell (VBI_EXECUTABLE is set by CMake).
inline CommandResult run_vbi(const std::string& args) {
  const std::string command = std::string(VBI_EXECUTABLE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// The whole file, or "" if it cannot be read.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace vbi::test
