// SUNDIALS IDA on the coupled vehicle–bridge system (matrix-embedded linear solver through the
// Schur-complement solve) against docs/theory.md §3.3's T1 table, which the independent CVODE modal
// reference reproduces to every printed digit (validation/reference_checks): min midspan
// deflection (and its time), max |body acceleration|, max |axle acceleration| over the crossing
// (front axle at x = 0 at t = 0 to the exit, 1 ms output grid), ζ = 0 and 3 % Rayleigh (modes 1,
// 2). IDA at rtol 1e-8 removes the time-step error, so what is left is the 20-element mesh and the
// modal truncation of the reference: tolerances 2e-4 (deflection, body) and 1e-3 (axle).
// Undamped, IDA must resolve the never-decaying high FE modes (~4e5 steps, ~4 s): tagged [long].
#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/analysis/crossing.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;

namespace {

struct Peaks {
  double min_deflection, t_min, body, axle;
};

Peaks peaks(double zeta) {
  Config config =
      Config::from_sources(std::string(VBI_SOURCE_DIR) + "/validation/ida_coupled/config.ini", {});
  config.set("bridge.damping_ratio", zeta == 0 ? "0" : "0.03");
  const CrossingResult r = simulate_crossing(read_scenario(config));
  const auto t = r.history.column("t");
  const auto w = r.history.column("bridge_mid_disp");
  const auto body = r.history.column("body_acc");
  const auto axle = r.history.column("axle1_acc");
  Peaks p{0, 0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (w[i] < p.min_deflection) p.min_deflection = w[i], p.t_min = t[i];
    p.body = std::max(p.body, std::abs(body[i]));
    p.axle = std::max(p.axle, std::abs(axle[i]));
  }
  return p;
}

void check(const Peaks& p, double w, double t, double body, double axle) {
  INFO("IDA: " << p.min_deflection << " at " << p.t_min << " s, body " << p.body << ", axle "
               << p.axle);
  CHECK(std::abs(p.min_deflection - w) / std::abs(w) < 2e-4);
  CHECK(std::abs(p.t_min - t) < 1e-3 + 1e-9);
  CHECK(std::abs(p.body - body) / body < 2e-4);
  CHECK(std::abs(p.axle - axle) / axle < 1e-3);
}

}  // namespace

TEST_CASE("IDA, coupled quarter car on the damped bridge vs the T1 table", "[validation]") {
  check(peaks(0.03), -6.693520e-4, 0.3210, 1.82812e-2, 1.07582e-1);
}

TEST_CASE("IDA, coupled quarter car on the undamped bridge vs the T1 table", "[validation][long]") {
  check(peaks(0.0), -6.896685e-4, 0.3180, 1.87417e-2, 1.44453e-1);
}
