// The ensemble runner and its statistics at library level, on small hand-made plans and results
// whose answers are known exactly (the CLI tests in tests/app/ensemble_cli_test.cpp check the
// files and the threads).
#include "vbi/analysis/ensemble.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "vbi/analysis/ensemble_summary.hpp"
#include "vbi/core/error.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

EnsembleVehicle preset(const std::string& name) { return {name, find_vehicle_preset(name)->spec}; }

/// The seed bridge, the vehicle starting 5 m before it, a smooth road.
Scenario base_scenario() {
  Scenario s;
  s.motion.start = -5.0;
  return s;
}

EnsemblePlan small_plan() {
  EnsemblePlan p;
  p.vehicles = {preset("quarter_car")};
  p.roads = {{"smooth", SmoothRoadSource{}}};
  p.speeds = {20.0};
  p.damping_ratios = {0.0, 0.05};
  p.n_profiles = 4;
  p.base_road_seed = 7;
  p.signals = {"axle1_acc"};
  return p;
}

SampleResult hand_made(const Ensemble& e, std::size_t index, double band_power) {
  SampleResult r;
  r.index = index;
  r.status = SampleStatus::ok;
  r.driven_speed = 20.0;
  r.band_power = {band_power};
  r.rms = {std::sqrt(band_power)};
  r.psd = {std::vector<double>(e.frequency_grid().size(), band_power)};
  return r;
}

}  // namespace

TEST_CASE("ensemble plan: every sample's coordinates once, profile fastest, paired seeds",
          "[analysis][ensemble]") {
  EnsemblePlan p = small_plan();
  p.vehicles = {preset("quarter_car"), preset("half_car")};
  p.speeds = {15.0, 20.0};
  p.damping_ratios = {0.0, 0.02, 0.05};
  REQUIRE(p.n_samples() == 2 * 1 * 2 * 3 * 4);
  std::set<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>> seen;
  for (std::size_t i = 0; i < p.n_samples(); ++i) {
    const SampleSpec s = p.sample(i);
    CHECK(s.index == i);
    CHECK(s.road_seed == 7 + s.profile);  // the same road for every level, vehicle and speed
    seen.insert({s.vehicle, s.speed, s.damping, s.profile});
  }
  CHECK(seen.size() == p.n_samples());
  const SampleSpec s = p.sample(1 + 4 * (2 + 3 * (1 + 2 * 1)));  // profile 1, level 2, speed 1
  CHECK(s.profile == 1);
  CHECK(s.damping == 2);
  CHECK(s.speed == 1);
  CHECK(s.vehicle == 1);
}

TEST_CASE("ensemble summary: quantiles, AUC, paired fraction and detectability by hand",
          "[analysis][ensemble]") {
  const Ensemble e(base_scenario(), PsdSettings{}, small_plan());
  // Samples 0..3: reference level, profiles 0..3; samples 4..7: ζ = 5 %.
  const double reference[] = {4, 3, 2, 1}, changed[] = {3.5, 2.5, 1.5, 0.5};
  std::vector<SampleResult> results;
  for (std::size_t i = 0; i < 4; ++i) results.push_back(hand_made(e, i, reference[i]));
  for (std::size_t i = 0; i < 4; ++i) results.push_back(hand_made(e, 4 + i, changed[i]));

  EnsembleSummary s = summarize(e, results);
  CHECK(s.n_planned == 8);
  CHECK(s.n_ok == 8);
  REQUIRE(s.groups.size() == 1);
  CHECK(s.groups[0].label == "quarter_car_smooth_v20");
  REQUIRE(s.groups[0].signals.size() == 1);
  const SignalSummary& sig = s.groups[0].signals[0];
  REQUIRE(sig.levels.size() == 2);
  CHECK(sig.levels[0].is_reference);
  CHECK(sig.levels[0].band_power_median == 2.5);
  CHECK(sig.levels[0].band_power_p05 == Approx(1.15).epsilon(1e-12));  // 1 + 0.05·3·(2 − 1)
  CHECK(sig.levels[0].band_power_p95 == Approx(3.85).epsilon(1e-12));
  // P(reference > changed) over the 16 pairs: 4 + 3 + 2 + 1 = 10 wins.
  CHECK(sig.levels[1].auc == Approx(10.0 / 16.0).epsilon(1e-15));
  CHECK(sig.levels[1].paired_fraction == 1.0);  // it falls on every road
  CHECK_FALSE(sig.smallest_detectable_change);  // AUC 0.625 < 0.9
  // PSD quantiles: the hand-made spectra are flat at the band power.
  REQUIRE(s.psd.size() == 1);
  REQUIRE(s.psd[0].size() == 2);
  CHECK(s.psd[0][0].mean.front() == Approx(2.5).epsilon(1e-15));
  CHECK(s.psd[0][1].p50.back() == Approx(2.0).epsilon(1e-15));

  // Every changed level below every reference value: AUC 1, detectable at Δζ = 5 %.
  for (std::size_t i = 4; i < 8; ++i) results[i] = hand_made(e, i, 0.1 * static_cast<double>(i));
  s = summarize(e, results);
  CHECK(s.groups[0].signals[0].levels[1].auc == 1.0);
  REQUIRE(s.groups[0].signals[0].smallest_detectable_change);
  CHECK(*s.groups[0].signals[0].smallest_detectable_change == Approx(0.05).epsilon(1e-15));

  // A failed sample is counted and left out of its cell.
  results[1].status = SampleStatus::failed;
  s = summarize(e, results);
  CHECK(s.n_failed == 1);
  CHECK(s.groups[0].signals[0].levels[0].n_ok == 3);
  CHECK(s.groups[0].signals[0].levels[0].band_power_median == 2.0);  // of {4, 2, 1}
}

TEST_CASE("ensemble sample: a pure function of its index, whatever the workspace has done",
          "[analysis][ensemble]") {
  EnsemblePlan p = small_plan();
  p.roads = {{"A", Iso8608RoadSource{}}};
  p.noise_rms = 0.01;
  p.speed_scatter = 0.5;
  const Ensemble e(base_scenario(), PsdSettings{}, p);
  const SampleResult fresh = e.run_sample(5);
  auto workspace = e.make_workspace();
  for (std::size_t i : {0, 3, 7, 2}) e.run_sample(i, *workspace);  // used by other samples first
  const SampleResult reused = e.run_sample(5, *workspace);
  REQUIRE(fresh.status == SampleStatus::ok);
  CHECK(reused.band_power == fresh.band_power);
  CHECK(reused.rms == fresh.rms);
  CHECK(reused.psd == fresh.psd);
  CHECK(reused.driven_speed == fresh.driven_speed);
  CHECK(fresh.driven_speed != 20.0);  // the scatter drew a speed
}

TEST_CASE("ensemble sample: sensor noise goes on the signal's sources in their own unit",
          "[analysis][ensemble]") {
  EnsemblePlan p = small_plan();
  p.vehicles = {preset("quarter_car"), preset("half_car")};
  p.signals = {"axle1_acc", "axle_difference"};
  const Ensemble clean(base_scenario(), PsdSettings{}, p);
  const double sigma = 0.3;  // [m/s²], large against the smooth-road response
  p.noise_rms = sigma;
  const Ensemble noisy(base_scenario(), PsdSettings{}, p);
  CHECK_FALSE(clean.applies(1, 0));  // the quarter car has no axle difference
  CHECK(clean.applies(1, 1));
  const std::size_t half_car_sample = 8;  // vehicle 1, level 0, profile 0
  const SampleResult q0 = clean.run_sample(0), q1 = noisy.run_sample(0);
  const SampleResult h0 = clean.run_sample(half_car_sample), h1 = noisy.run_sample(half_car_sample);
  CHECK(std::isnan(q1.band_power[1]));
  // White noise adds its variance to the mean square: σ² on one axle, 2σ² on the difference of
  // two independently noisy axles. ~750 samples in a window: the estimate scatters by ~5 %.
  const auto added = [](double clean_rms, double noisy_rms) {
    return noisy_rms * noisy_rms - clean_rms * clean_rms;
  };
  CHECK(added(q0.rms[0], q1.rms[0]) == Approx(sigma * sigma).epsilon(0.15));
  CHECK(added(h0.rms[0], h1.rms[0]) == Approx(sigma * sigma).epsilon(0.15));
  CHECK(added(h0.rms[1], h1.rms[1]) == Approx(2 * sigma * sigma).epsilon(0.15));
}

TEST_CASE("ensemble: plans the crossings cannot run are refused naming the parameter",
          "[analysis][ensemble]") {
  const auto parameter_of = [](const Scenario& s, const PsdSettings& psd, const EnsemblePlan& p) {
    try {
      Ensemble e(s, psd, p);
    } catch (const SpecError& error) {
      return static_cast<int>(error.parameter());
    }
    return -1;
  };
  EnsemblePlan p = small_plan();
  p.signals = {"wheel_spin"};
  CHECK(parameter_of(base_scenario(), PsdSettings{}, p) ==
        static_cast<int>(ParameterId::ensemble_signals));
  p = small_plan();
  p.speeds = {2.0};  // 7.5 s on the bridge: 7501 samples > 4096
  CHECK(parameter_of(base_scenario(), PsdSettings{}, p) ==
        static_cast<int>(ParameterId::psd_n_fft));
  Scenario s = base_scenario();
  s.solver.end_time = 0.5;
  CHECK(parameter_of(s, PsdSettings{}, small_plan()) == static_cast<int>(ParameterId::solver_end));
  s = base_scenario();
  s.solver.dt = 0.08;  // Nyquist 6.25 Hz, below f1 + 1 Hz
  CHECK(parameter_of(s, PsdSettings{}, small_plan()) == static_cast<int>(ParameterId::solver_dt));
}
