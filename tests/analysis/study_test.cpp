// Studies at library level: the plan's index layout, the draws, and the answers a study must get
// right whatever it is asked (no leakage between identical levels, a bridge sensor's identified
// frequency at the damaged f1). The CLI tests (tests/app/ensemble_cli_test.cpp) check the files,
// the threads and the partitions.
#include "vbi/analysis/study.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>

#include "../support/study_runs.hpp"
#include "vbi/analysis/study_summary.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/structure/bridge.hpp"

using namespace vbi;
using vbi::test::run_all;
using vbi::test::run_samples;

namespace {

using Keys = std::vector<std::pair<std::string, std::string>>;

/// The configuration of `keys`, as a config file or the command line would give them.
Config config_of(const Keys& keys) {
  Config c;
  for (const auto& [k, v] : keys) c.set(k, v);
  return c;
}

}  // namespace

TEST_CASE("study plan: every sample once, replicate fastest, then level, then the axes",
          "[analysis][study]") {
  StudyPlan p;
  p.condition = {"bridge.damage", {"none", "a", "b"}, {"none", "a", "b"}, {}};
  p.axes = {{"vehicle.model", {"quarter_car", "half_car"}}, {"vehicle.speed", {"15", "20"}}};
  p.replicates = 4;
  REQUIRE(p.n_groups() == 4);
  REQUIRE(p.n_samples() == 4 * 3 * 4);
  std::set<std::tuple<std::size_t, std::size_t, std::size_t>> seen;
  for (std::size_t i = 0; i < p.n_samples(); ++i) {
    const SampleCoordinates s = p.sample(i);
    CHECK(s.replicate == i % 4);
    CHECK(s.level == (i / 4) % 3);
    CHECK(s.group == i / 12);
    CHECK(s.cell == s.group * 3 + s.level);
    CHECK(s.axis_levels[0] == s.group / 2);  // axis 0 the most significant
    CHECK(s.axis_levels[1] == s.group % 2);
    seen.insert({s.group, s.level, s.replicate});
  }
  CHECK(seen.size() == p.n_samples());
  CHECK(p.group_label(1) == "vehicle.model=quarter_car vehicle.speed=20");
  CHECK_THROWS_AS(p.sample(p.n_samples()), PreconditionError);
}

TEST_CASE("distributions: moments, bounds and invalid parameters", "[analysis][study]") {
  const auto moments = [](const Distribution& d) {
    std::mt19937_64 engine(42);
    double s = 0, ss = 0, lo = 1e300, hi = -1e300;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double x = d.draw(engine);
      s += x, ss += x * x, lo = std::min(lo, x), hi = std::max(hi, x);
    }
    const double mean = s / n;
    return std::array<double, 4>{mean, std::sqrt(ss / n - mean * mean), lo, hi};
  };
  // Standard errors at n = 2e5: mean sd/447, sd ~ sd/632; the tolerances are > 4 of them.
  const auto normal = moments({Distribution::Kind::normal, 16200, 1500});
  CHECK(normal[0] == Approx(16200).margin(15));
  CHECK(normal[1] == Approx(1500).margin(10));
  const auto uniform = moments({Distribution::Kind::uniform, 3.3e10, 3.7e10});
  CHECK(uniform[0] == Approx(3.5e10).margin(5e7));
  CHECK(uniform[1] == Approx(4e9 / std::sqrt(12.0)).margin(4e6));
  CHECK(uniform[2] >= 3.3e10);
  CHECK(uniform[3] < 3.7e10);
  Distribution t{Distribution::Kind::truncated_normal, 0, 1};
  t.low = 0.0, t.high = 10.0;  // the half-normal: mean sqrt(2/pi), sd sqrt(1 - 2/pi)
  const auto half = moments(t);
  CHECK(half[0] == Approx(std::sqrt(2 / M_PI)).margin(0.005));
  CHECK(half[1] == Approx(std::sqrt(1 - 2 / M_PI)).margin(0.005));
  CHECK(half[2] >= 0.0);
  // lognormal(mu, sigma): mean exp(mu + sigma^2/2).
  const auto logn = moments({Distribution::Kind::lognormal, 0.0, 0.25});
  CHECK(logn[0] == Approx(std::exp(0.25 * 0.25 / 2)).margin(0.003));
  CHECK(logn[2] > 0.0);
  CHECK_FALSE(distribution_problem({Distribution::Kind::normal, 1, 0}).empty());
  CHECK_FALSE(distribution_problem({Distribution::Kind::uniform, 2, 1}).empty());
  Distribution far{Distribution::Kind::truncated_normal, 0, 1};
  far.low = 8, far.high = 9;  // 6e-16 of the probability
  CHECK_FALSE(distribution_problem(far).empty());
}

TEST_CASE("study: identical condition levels cannot be told apart (AUC 0.5 +- 0.1)",
          "[analysis][study]") {
  // No leakage through the band (fixed from the reference) or the seeds: two levels with the
  // same value meet the same roads with independent sensor noise, so every indicator's AUC must be
  // 0.5 up to the noise's scatter (SE of an AUC of 40 vs 40 independent values is 0.065; the paired
  // roads make it far smaller).
  const Config c =
      config_of({{"road.profile", "iso8608"},
                 {"vehicle.start", "-10"},
                 {"study.condition", "bridge.damping_ratio"},
                 {"study.levels", "0.03 | 0.03"},
                 {"study.labels", "first,second"},
                 {"study.replicates", "40"},
                 {"study.signals", "axle1_acc,axle_difference,contact1_acc,bridge_mid_acc"},
                 {"study.indicators", "band_power,rms,peak_frequency"},
                 {"study.noise_density.acc", "1e-3"},
                 {"study.scatter.vehicle.speed", "normal(0, 0.5)"}});
  const StudyInput in = read_study(c);
  const Study study = make_study(in);
  REQUIRE(study.n_structures() == 1);  // identical levels share one bridge
  const StudySummary summary = summarize(study, run_all(study), 2);
  REQUIRE(summary.n_ok == 80);
  std::size_t checked = 0;
  for (const GroupSummary& g : summary.groups)
    for (const IndicatorSummary& ind : g.indicators)
      for (const LevelSummary& l : ind.levels) {
        if (l.is_reference) continue;
        INFO(ind.name);
        CHECK(l.power.auc_rank == Approx(0.5).margin(0.1));
        ++checked;
      }
  CHECK(checked == 12);
}

TEST_CASE("study: a bridge sensor's identified frequency tracks the damaged f1",
          "[analysis][study]") {
  // A quarter car at 2 m/s: the midspan record lasts T = 7.5 s, a Rayleigh resolution 1/T of
  // 0.13 Hz; EJ x 0.7 and x 0.5 over the whole span lower f1 by sqrt(factor). The identified peak
  // must lie within 1/T of each bridge's own f1 (found: within 0.01 Hz).
  const Config c = config_of({{"vehicle.model", "quarter_car"},
                              {"vehicle.speed", "2"},
                              {"vehicle.start", "-1"},
                              {"psd.n_fft", "16384"},
                              {"study.condition", "bridge.damage"},
                              {"study.levels", "none | 0:15:0.7 | 0:15:0.5"},
                              {"study.replicates", "1"},
                              {"study.signals", "bridge_mid_acc"},
                              {"study.indicators", "peak_frequency"},
                              {"study.search_band", "3:8"}});
  const StudyInput in = read_study(c);
  const Study study = make_study(in);
  CHECK(study.n_structures() == 3);
  const std::vector<SampleResult> results = run_all(study);
  const double resolution = 1.0 / (15.0 / 2.0);
  for (const SampleResult& r : results) {
    REQUIRE(r.status == SampleStatus::ok);
    const Scenario& cell = study.cell_scenario(study.sample(r.index).cell);
    const double f1 = Bridge(cell.beam, cell.damping).fundamental_frequency_hz();
    CHECK(r.indicators[0] == Approx(f1).margin(resolution));
  }
  CHECK(results[2].indicators[0] < results[1].indicators[0] - 0.5);
}

TEST_CASE("study: bad plans are one line naming the study key", "[analysis][study]") {
  const auto refused = [](const Keys& keys) {
    try {
      read_study(config_of(keys));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused(Keys{{"study.axis.vehicle.sped", "10|20"}}),
             Catch::StartsWith("study.axis.vehicle.sped"));
  CHECK_THAT(refused(Keys{{"study.axis.vehicle.speed", "10|-20"}}),
             Catch::StartsWith("study.axis.vehicle.speed") && Catch::Contains("-20"));
  CHECK_THAT(refused(Keys{{"study.condition", "bridge.damage"}, {"study.levels", "none"}}),
             Catch::StartsWith("study.levels") && Catch::Contains("at least two levels"));
  CHECK_THAT(
      refused(Keys{{"study.condition", "bridge.damage"}, {"study.levels", "none | 7.1:7.0:0.8"}}),
      Catch::StartsWith("study.levels") && Catch::Contains("x0 < x1"));
  CHECK_THAT(refused(Keys{{"study.condition", "bridge.support_damage"},
                          {"study.levels", "none | 2:vertical:0.5"}}),
             Catch::StartsWith("study.levels") && Catch::Contains("only a spring"));
  CHECK_THAT(refused(Keys{{"study.draw.vehicle.body_mass", "normal(16200, -3)"}}),
             Catch::StartsWith("study.draw.vehicle.body_mass") && Catch::Contains("sd > 0"));
  CHECK_THAT(refused(Keys{{"study.draw.vehicle.body_mass", "gamma(2, 3)"}}),
             Catch::StartsWith("study.draw.vehicle.body_mass"));
  CHECK_THAT(refused(Keys{{"study.draw.vehicle.model", "uniform(1, 2)"}}),
             Catch::StartsWith("study.draw.vehicle.model"));
  CHECK_THAT(refused(Keys{{"study.scatter.vehicle.body_mass", "normal(0, 100)"}}),
             Catch::StartsWith("study.scatter.vehicle.body_mass") && Catch::Contains("number"));
  CHECK_THAT(refused(Keys{{"study.noise.axle9_acc", "0.1"}}),
             Catch::StartsWith("study.noise.axle9_acc"));
  CHECK_THAT(refused(Keys{{"study.axis.study.seed", "1|2"}}),
             Catch::StartsWith("study.axis.study.seed"));
  CHECK_THAT(refused(Keys{{"study.band", "6:4"}}), Catch::StartsWith("study.band"));
}

TEST_CASE("study: the structures of cells in order of first appearance, -0 as +0",
          "[analysis][study]") {
  std::vector<Scenario> cells(6);
  cells[0].damping.damping_ratio = 0.0;
  cells[1].damping.damping_ratio = 0.05;
  cells[2].damping.damping_ratio = -0.0;  // == 0.0: the first cell's structure
  cells[3].beam.damage = {{1.0, 2.0, 0.5}};
  cells[4].damping.damping_ratio = 0.05;
  cells[5].beam.span_lengths = {15.0, 15.0};
  CHECK(structure_indices(cells) == std::vector<std::size_t>{0, 1, 0, 2, 1, 3});
}

TEST_CASE("study: planning past --max-memory is refused before any cell is built, with the "
          "estimate",
          "[analysis][study]") {
  std::string levels = "0";
  for (int i = 1; i < 1000; ++i) levels += " | " + std::to_string(i * 1e-4);
  const Config config =
      config_of({{"study.condition", "bridge.damping_ratio"}, {"study.levels", levels}});
  // 1000 cells of as many bridges: 8 KiB a cell and 40 DOFs x 700 B a bridge, 35 MiB.
  CHECK(planning_bytes(1000, 1000, 700.0 * 40) == Approx(1000 * (8192.0 + 28000.0)));
  std::string message;
  try {
    read_study(config, 16.0 * (1u << 20));
  } catch (const InputError& e) {
    message = e.what();
  }
  CHECK_THAT(message, Catch::StartsWith("study.levels") &&
                          Catch::Contains("planning the study's 1000 cells would need about 0.03 "
                                          "GiB") &&
                          Catch::Contains("--max-memory"));
  CHECK(read_study(config, 64.0 * (1u << 20)).cells.size() == 1000);
}

TEST_CASE("study: the run order groups the samples of one road (replicate), then by index",
          "[analysis][study]") {
  const Study study = make_study(read_study(config_of(
      {{"road.profile", "iso8608"}, {"vehicle.start", "-5"}, {"ensemble.damping_ratios", "0,0.05"},
       {"ensemble.speeds", "15,20"}, {"ensemble.profiles", "3"}})));
  const std::size_t n = study.plan().n_samples();
  REQUIRE(n == 12);
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = n - 1 - i;  // any order in
  const std::vector<std::size_t> order = study.road_order(all);
  REQUIRE(order.size() == n);
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t ra = study.sample(order[k - 1]).replicate, rb = study.sample(order[k]).replicate;
    INFO("position " << k);
    CHECK((ra < rb || (ra == rb && order[k - 1] < order[k])));
  }
  // A part keeps only its own indices.
  CHECK(study.road_order({7, 2}) == (study.sample(7).replicate < study.sample(2).replicate
                                         ? std::vector<std::size_t>{7, 2}
                                         : std::vector<std::size_t>{2, 7}));
}

TEST_CASE("study: identical results for 1 and 2 threads and for two halves joined",
          "[analysis][study]") {
  // Every random number is a function of (seed, index, name): a draw of the body mass, a speed
  // scatter, sensor noise on two kinds of column, class A roads.
  const Config c =
      config_of({{"road.profile", "iso8608"},
                 {"vehicle.start", "-10"},
                 {"study.condition", "bridge.damage"},
                 {"study.levels", "none | 6.75:8.25:0.7"},
                 {"study.replicates", "5"},
                 {"study.axis.vehicle.speed", "15 | 25"},
                 {"study.draw.vehicle.body_mass", "truncated_normal(16200, 1500, 12000, 20000)"},
                 {"study.scatter.vehicle.speed", "normal(0, 0.3)"},
                 {"study.signals", "axle1_acc,axle_difference,contact1_disp,bridge_mid_disp"},
                 {"study.indicators", "band_power,rms,peak_frequency"},
                 {"study.noise.acc", "0.02"},
                 {"study.noise_density.disp", "1e-6"},
                 {"study.sampling_rate", "200"},
                 {"study.anti_alias", "60"}});
  const StudyInput in = read_study(c);
  const Study study = make_study(in);
  const std::size_t n = study.plan().n_samples();
  REQUIRE(n == 20);
  // Equal values, NaN (an unidentified peak) equal to NaN.
  const auto same_values = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
    return true;
  };
  const auto same = [&](const SampleResult& a, const SampleResult& b) {
    return a.index == b.index && a.status == b.status && same_values(a.indicators, b.indicators) &&
           a.draws == b.draws && a.psd == b.psd && a.driven_speed == b.driven_speed;
  };
  const std::vector<SampleResult> one = run_all(study, 1);
  const std::vector<SampleResult> two = run_all(study);
  // Two halves, each run by its own Study (as two processes would), joined (the second half
  // first).
  std::vector<SampleResult> halves;
  for (const auto& part : {std::pair<std::size_t, std::size_t>{n / 2, n}, {0, n / 2}}) {
    const Study own = make_study(read_study(c));
    std::vector<std::size_t> indices;
    for (std::size_t i = part.first; i < part.second; ++i) indices.push_back(i);
    for (SampleResult& r : run_samples(own, indices, 2)) halves.push_back(std::move(r));
  }
  std::sort(halves.begin(), halves.end(),
            [](const SampleResult& a, const SampleResult& b) { return a.index < b.index; });
  REQUIRE(one.size() == n);
  REQUIRE(two.size() == n);
  REQUIRE(halves.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    INFO("sample " << i << ": " << one[i].message);
    CHECK(one[i].status == SampleStatus::ok);
    CHECK(same(one[i], two[i]));
    CHECK(same(one[i], halves[i]));
  }
  // The draws are the plan's: two draws per sample, the body mass within its truncation, and the
  // paired design: both levels of a group meet the same road but not the same draws.
  CHECK(one[0].draws.size() == 2);
  for (const SampleResult& r : one) CHECK((r.draws[0] >= 12000 && r.draws[0] <= 20000));
  CHECK(one[0].draws != one[5].draws);
}

TEST_CASE("study: the cells that differ only in the bridge share their approaches",
          "[analysis][study]") {
  const auto study_of = [](const Keys& keys) { return make_study(read_study(config_of(keys))); };
  const Keys base{{"road.profile", "iso8608"}, {"vehicle.start", "-5"}, {"study.replicates", "2"}};
  // A damage condition and a speed axis: the levels of a group share, the groups do not.
  Keys damage = base;
  damage.insert(damage.end(), {{"study.condition", "bridge.damage"},
                               {"study.levels", "none | 6.75:8.25:0.7 | 0:15:0.8"},
                               {"study.axis.vehicle.speed", "15 | 25"}});
  const Study by_damage = study_of(damage);
  CHECK(by_damage.shares_approaches());
  CHECK(by_damage.approach_class(0) == by_damage.approach_class(1));
  CHECK(by_damage.approach_class(0) == by_damage.approach_class(2));
  CHECK(by_damage.approach_class(3) == by_damage.approach_class(5));
  CHECK(by_damage.approach_class(0) != by_damage.approach_class(3));
  // A vehicle condition over a damping axis: the groups share, the levels do not.
  Keys vehicles = base;
  vehicles.insert(vehicles.end(), {{"study.condition", "vehicle.body_mass"},
                                   {"study.levels", "16200 | 18000"},
                                   {"study.axis.bridge.damping_ratio", "0.01 | 0.03"}});
  const Study by_vehicle = study_of(vehicles);
  CHECK(by_vehicle.approach_class(0) != by_vehicle.approach_class(1));
  CHECK(by_vehicle.approach_class(0) == by_vehicle.approach_class(2));
  CHECK(by_vehicle.approach_class(1) == by_vehicle.approach_class(3));
  // Spans of another length: the vehicles meet the bridge at the same time, but every length is
  // a class of its own.
  Keys spans = base;
  spans.insert(spans.end(), {{"study.condition", "bridge.spans"}, {"study.levels", "15 | 20"}});
  const Study by_span = study_of(spans);
  CHECK(by_span.approach_class(0) != by_span.approach_class(1));
  // A drawn vehicle key gives every sample its own vehicle; a drawn bridge key keeps sharing.
  Keys drawn_mass = damage;
  drawn_mass.push_back({"study.draw.vehicle.body_mass", "normal(16200, 100)"});
  CHECK_FALSE(study_of(drawn_mass).shares_approaches());
  Keys drawn_damping = damage;
  drawn_damping.push_back({"study.draw.bridge.damping_ratio", "uniform(0.01, 0.03)"});
  CHECK(study_of(drawn_damping).shares_approaches());
}

TEST_CASE("study: shared approaches give the bits of approaches of their own on any threads",
          "[analysis][study]") {
  // A damage condition (the levels of a replicate share one approach), a speed axis, a drawn
  // damping ratio (still shared), noise and resampled sensors; the same plan with nothing marked
  // as the bridge's drives every approach on its own.
  const Config c =
      config_of({{"road.profile", "iso8608"},
                 {"vehicle.start", "-10"},
                 {"study.condition", "bridge.damage"},
                 {"study.levels", "none | 6.75:8.25:0.7 | 0:15:0.8"},
                 {"study.replicates", "3"},
                 {"study.axis.vehicle.speed", "15 | 25"},
                 {"study.draw.bridge.damping_ratio", "uniform(0.01, 0.03)"},
                 {"study.signals", "axle1_acc,axle_difference,bridge_mid_acc"},
                 {"study.indicators", "band_power,rms"},
                 {"study.noise.acc", "0.02"},
                 {"study.sampling_rate", "200"},
                 {"study.anti_alias", "60"}});
  const StudyInput in = read_study(c);
  const Study shared = make_study(in);
  REQUIRE(shared.shares_approaches());
  StudyInput alone_input = in;
  alone_input.plan.condition.bridge_only = false;
  for (StudyAxis& a : alone_input.plan.axes) a.bridge_only = false;
  const Study alone = make_study(alone_input);
  for (std::size_t cell = 1; cell < alone.plan().n_cells(); ++cell)
    CHECK(alone.approach_class(cell) != alone.approach_class(0));
  const std::size_t n = shared.plan().n_samples();
  REQUIRE(n == 18);
  const std::vector<SampleResult> reference = run_all(alone, 1);
  for (const auto& [study, threads] :
       {std::pair<const Study*, int>{&shared, 1}, {&shared, 2}, {&alone, 2}}) {
    const std::vector<SampleResult> results = run_all(*study, threads);
    REQUIRE(results.size() == n);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("sample " << i << " on " << threads << " threads: " << results[i].message);
      CHECK(results[i].status == SampleStatus::ok);
      CHECK(results[i].indicators == reference[i].indicators);
      CHECK(results[i].psd == reference[i].psd);
      CHECK(results[i].draws == reference[i].draws);
    }
  }
}

TEST_CASE("study summary: quantiles, AUC, paired fraction and crossings needed by hand",
          "[analysis][study]") {
  // (An ISO 8608 road: replicates on a smooth road would be copies, and are refused.)
  const Config c = config_of({{"vehicle.model", "quarter_car"},
                              {"vehicle.start", "-5"},
                              {"road.profile", "iso8608"},
                              {"study.condition", "bridge.damping_ratio"},
                              {"study.levels", "0 | 0.02 | 0.05"},
                              {"study.replicates", "4"},
                              {"study.signals", "axle1_acc"},
                              {"study.indicators", "band_power"}});
  const StudyInput in = read_study(c);
  const Study study = make_study(in);
  REQUIRE(study.plan().n_samples() == 12);
  // Reference 1, 2, 3, 4; level 1 the same +0.5 on replicates 0..2 and -0.5 on replicate 3;
  // level 2 at 10 + replicate: separated. Replicate 1 of level 2 failed.
  std::vector<SampleResult> results;
  const std::size_t n_bins = study.frequency_grid().size();
  for (std::size_t i = 0; i < 12; ++i) {
    const SampleCoordinates s = study.sample(i);
    SampleResult r;
    r.index = i;
    r.status = SampleStatus::ok;
    r.driven_speed = 20;
    const double x = 1.0 + static_cast<double>(s.replicate);
    const double v = s.level == 0 ? x : s.level == 1 ? x + (s.replicate < 3 ? 0.5 : -0.5) : 9 + x;
    r.indicators = {v};
    r.psd = {std::vector<double>(n_bins, v)};
    if (s.level == 2 && s.replicate == 1) {
      r.status = SampleStatus::failed;
      r.indicators = {std::nan("")};
      r.psd = {{}};
    }
    results.push_back(r);
  }
  const StudySummary summary = summarize(study, results, 1);
  CHECK(summary.n_ok == 11);
  CHECK(summary.n_failed == 1);
  REQUIRE(summary.groups.size() == 1);
  REQUIRE(summary.groups[0].indicators.size() == 1);
  const IndicatorSummary& ind = summary.groups[0].indicators[0];
  CHECK(ind.name == "axle1_acc_band_power");
  REQUIRE(ind.levels.size() == 3);
  CHECK(ind.levels[0].is_reference);
  CHECK(ind.levels[0].median == Approx(2.5));
  CHECK(ind.levels[0].n_ok == 4);
  CHECK(*ind.levels[1].change == Approx(0.02));
  // Level 1 is {1.5, 2.5, 3.5, 3.5} against {1, 2, 3, 4}: 1 + 2 + 3 + 3 = 9 of 16 pairs up.
  CHECK(ind.levels[1].power.auc_rank == Approx(9.0 / 16));
  CHECK(ind.levels[1].paired_fraction_increase == Approx(0.75));
  // Paired differences 0.5, 0.5, 0.5, -0.5: the t interval of the change holds 0.
  CHECK(ind.levels[1].power.verdict == PowerVerdict::no_change);
  // Level 2 {10, -, 12, 13} against {1, -, 3, 4} on the three complete pairs: separated (AUC 1),
  // the same +9 on every pair (the t interval of the change is [9, 9]), but three replicates
  // are fewer than a statement needs (and could not size the standardised change: the spread's
  // own uncertainty, t(2) = 4.30, leaves δ in [1.18, 7.15] around 4.17).
  CHECK(ind.levels[2].n_ok == 3);
  CHECK(ind.levels[2].power.n_reference == 3);
  CHECK(ind.levels[2].power.auc_rank == 1.0);
  CHECK(ind.levels[2].power.direction == 1);
  CHECK(ind.levels[2].power.effect == Approx(9.0 / std::sqrt(14.0 / 3.0)));
  CHECK(ind.levels[2].power.verdict == PowerVerdict::too_few);  // 3 of the 10 a statement needs
  CHECK_FALSE(ind.levels[2].power.crossings_needed);
  CHECK_FALSE(ind.first_detected_level);
  // PSD quantiles over the replicates: the mean of a constant spectrum per sample.
  bool found = false;
  for (const PsdQuantiles& q : summary.psd)
    if (q.level == 2) {
      found = true;
      CHECK(q.mean[0] == Approx((10 + 12 + 13) / 3.0));
      CHECK(q.p50[0] == Approx(12));
    }
  CHECK(found);
}

TEST_CASE("study: a cell sets its axis and draw values as numbers, and given keys still win "
          "over a bridge preset axis",
          "[analysis][study]") {
  SECTION("a speed axis reaches the cells bit for bit") {
    const double speed = 0.1 + 0.2 + 15.0;  // not a short decimal
    Config c = config_of({{"study.replicates", "1"}, {"ensemble.damping_ratios", "0,0.02"}});
    c.set("ensemble.speeds", "10, 20");
    StudyInput in = read_study(c);
    REQUIRE(in.cells.size() == 4);
    CHECK(in.cells[0].motion.speed == 10.0);
    CHECK(in.cells[3].motion.speed == 20.0);
    // The drawn scenario takes the drawn value itself.
    Config d = config_of({{"study.replicates", "2"},
                          {"ensemble.damping_ratios", "0,0.02"},
                          {"study.draw.vehicle.body_mass", "uniform(14000, 16000)"}});
    StudyInput drawn = read_study(d);
    REQUIRE(drawn.drawn);
    const double mass = 1000.0 * speed;
    const Scenario s = drawn.drawn(1, {mass});
    REQUIRE(vehicle_of(s) != nullptr);
    CHECK(vehicle_of(s)->body_mass == mass);
  }
  SECTION("bridge.spans given beside a bridge.preset axis is every cell's span") {
    StudyInput in = read_study(config_of({{"study.replicates", "1"},
                                          {"ensemble.damping_ratios", "0,0.02"},
                                          {"bridge.spans", "14"},
                                          {"study.axis.bridge.preset", "tbeam_9m | tbeam_13m"}}));
    REQUIRE(in.cells.size() == 4);
    for (const Scenario& s : in.cells) CHECK(s.beam.total_length() == 14.0);
    CHECK(in.cells[0].beam.second_moment_of_area == 0.1139);  // the preset's J
    CHECK(in.cells[3].beam.second_moment_of_area == 0.3433);
  }
  SECTION("a draw over a key that takes no number is refused, saying what the key takes") {
    try {
      (void)read_study(config_of({{"study.replicates", "2"},
                                  {"ensemble.damping_ratios", "0,0.02"},
                                  {"study.draw.solver.integrator", "uniform(1, 2)"}}));
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("study.draw.solver.integrator") &&
                               Catch::Contains("takes no number"));
    }
  }
}
