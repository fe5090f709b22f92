#pragma once
// The progress of the phases after the crossings (reading the records back, the statistics, the
// files) on stderr, in the style of the crossings' own progress: silent for a phase that ends
// within a second, then a line (a bar on a terminal) at most once a second, with the rate's ETA.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace vbi::app {

class PhaseProgress {
 public:
  explicit PhaseProgress(std::string command) : command_(std::move(command)) {}

  void operator()(const char* phase, std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (phase_ != phase) {  // a new phase: its own clock
      finish();
      phase_ = phase;
      start_ = last_ = now;
      shown_ = false;
    }
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const bool last = done >= total;
    if (elapsed < 1.0 || (!last && std::chrono::duration<double>(now - last_).count() < 1.0))
      return;
    last_ = now;
    shown_ = true;
    const double fraction = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1;
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "%svbi %s: %s %zu/%zu (%d %%), ETA %.0f s%s", tty_ ? "\r" : "",
                 command_.c_str(), phase_.c_str(), done, total, static_cast<int>(100 * fraction),
                 eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
  }

  ~PhaseProgress() { finish(); }

 private:
  void finish() {
    if (shown_ && tty_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

  std::string command_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_, last_;
  bool shown_ = false;
  bool tty_ = isatty(STDERR_FILENO) == 1;
};

}  // namespace vbi::app
