// The statistics a study prints as its answer, verified like the physics (docs/theory.md §9,
// analysis/power_analysis.hpp). Every case draws synthetic indicators of known distribution, so
// the truth is known in closed form; the data come from std::mt19937_64 through Box–Muller (the
// engine's output is fixed by the standard), so every run draws the same numbers.
//
// (a) Calibration in the null. Reference and changed values of one distribution — normal,
//     log-normal (σ_log = 0.5: a band power) and a two-humped mixture (80 % N(0, 1), 20 % N(4, 1):
//     an identified frequency that sometimes locks onto another peak) — independent or paired
//     through a shared "road" term (correlation 0.8), 20, 30 and 200 replicates: 18
//     configurations × 1 000 null cells = 18 000 cells. Stated: the fraction of cells that state
//     a number of crossings; its 95 % Wilson upper bound must be <= α = 0.05. Also the fraction
//     in which the direction is established (the t interval of the mean change excludes 0: the
//     paired or Welch t-test at α): in every configuration within the 99.9 % binomial band of α
//     (the test's own calibration; measured 0.042–0.054 over 4 000 cells each).
// (b) Coverage with a change. Normal populations of one σ and separation d ∈ {0.25, 0.5, 1, 2}
//     (δ = d/√2), 30 and 200 replicates, independent and paired (correlation 0.8), 1 000 data
//     sets each: the (1 − α) interval of δ must hold the true δ in 0.95 ± 0.025 of the sets, and
//     miss it from above (the case in which a stated n is too small) in at most α/2 + 0.015.
// (b2) Few, strongly correlated pairs (10 and 20; correlation 0.9 and 0.99: the road dominates),
//     d ∈ {0.5, 1, 1.5} near the plan's small n, 4 000 data sets each: the interval of δ is too
//     short there (the spread's own uncertainty; coverage 0.88–0.91), yet a stated number of
//     crossings must be too small, Φ(√n δ) < 0.9, in at most α/2 + 0.01 of the sets.
// (c) Power against the closed form. Two normal populations of one σ and separation d have
//     AUC_n = Φ(d √n / √2) for the mean of n crossings. For d ∈ {0.3, 0.5, 1, 2}, 40 data sets
//     of 5 000 independent values a side: the mean point AUC_n within 0.005 of it at every n of
//     the default plan that all 40 support, and in every set the reported crossings needed the
//     closed form's smallest n of the plan reaching 0.9, or the next n of the plan (the statement
//     is from the lower bound).
// (d) The one-crossing AUC against an independent rank computation: the Mann–Whitney count over
//     all pairs (ties ½), exactly, on integer data with many ties; DeLong's interval against the
//     placement values counted pair by pair (1e-12); and its coverage of the exact AUC
//     Φ(d/√2) of two normal populations (200 a side, d = 0.5 and 1.5, 1 000 sets): 0.95 ± 0.025.
// (e) A real null study and a real change, through the command line: the null design
//     (half car, class A, speeds 15 | 20 | 25 with 0.5 m/s scatter, 30 replicates, two conditions
//     that are the same bridge, 6 indicators, 5 study seeds: 90 cells) states a number in <= 5 %
//     of its cells; and examples/damage_study.ini states a number for the EJ −30 % level of
//     bridge_mid_acc_peak_frequency at 15 and 25 m/s, and its answer.md is the table the user
//     guide quotes (docs/guide/studies.md).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "vbi/analysis/power_analysis.hpp"

using namespace vbi;

namespace {

const double pi = std::acos(-1.0);

double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

class Normals {
 public:
  explicit Normals(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
  }
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

enum class Shape { normal, lognormal, two_humped };

// One value of `shape` with the shared term `common` (its weight in the normal part).
double draw(Shape shape, Normals& g, double common, double rho) {
  const double z = std::sqrt(rho) * common + std::sqrt(1.0 - rho) * g();
  switch (shape) {
    case Shape::normal:
      return z;
    case Shape::lognormal:
      return std::exp(0.5 * z);
    case Shape::two_humped:
      return g.uniform() < 0.2 ? 4.0 + z : z;
  }
  return z;
}

struct Pair {
  std::vector<double> reference, changed;
};

// p replicates; the changed values shifted by `shift`; paired through a common term per
// replicate with correlation rho (0: independent samples).
Pair sample(Shape shape, std::size_t p, double shift, double rho, Normals& g) {
  Pair s;
  for (std::size_t i = 0; i < p; ++i) {
    const double common = g();
    s.reference.push_back(draw(shape, g, common, rho));
    s.changed.push_back(draw(shape, g, common, rho) + shift);
  }
  return s;
}

// Wilson's score interval of a binomial proportion k/n at normal quantile z.
double wilson_upper(double k, double n, double z = 1.959964) {
  const double p = k / n;
  return (p + z * z / (2 * n) + z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n))) /
         (1 + z * z / n);
}

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  REQUIRE(pclose(pipe) == 0);
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The cells of answer.csv: header, then rows of indicator, cell, cell, ...
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        row.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

bool is_number(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

TEST_CASE("statistics (a): in null studies a number of crossings is stated in <= alpha of cells",
          "[statistics]") {
  const double alpha = 0.05;
  PowerAnalysisOptions options;  // the defaults of a study: target 0.9, α 0.05, n 1 … 100
  std::size_t all_cells = 0, all_stated = 0;
  Normals g(20261225);
  for (Shape shape : {Shape::normal, Shape::lognormal, Shape::two_humped})
    for (double rho : {0.0, 0.8})
      for (std::size_t p : {20, 30, 200}) {
        options.paired = rho > 0;
        const std::size_t cells = 1000;
        std::size_t stated = 0, directed = 0;
        for (std::size_t k = 0; k < cells; ++k) {
          const Pair s = sample(shape, p, 0.0, rho, g);
          const PowerAnalysis a = analyse_power(s.reference, s.changed, options);
          stated += a.crossings_needed ? 1 : 0;
          directed += a.direction != 0 ? 1 : 0;
        }
        all_cells += cells;
        all_stated += stated;
        INFO("shape " << static_cast<int>(shape) << ", rho " << rho << ", " << p
                      << " replicates: stated " << stated << ", direction " << directed << " of "
                      << cells);
        // The 99.9 % band of Binomial(1000, α): 50 ± 22.7.
        const double n = static_cast<double>(cells), band = 3.29 * std::sqrt(n * alpha * 0.95);
        CHECK(static_cast<double>(directed) >= n * alpha - band);
        CHECK(static_cast<double>(directed) <= n * alpha + band);
      }
  const double rate = static_cast<double>(all_stated) / static_cast<double>(all_cells);
  const double upper = wilson_upper(static_cast<double>(all_stated), static_cast<double>(all_cells));
  std::printf("statistics (a): %zu of %zu null cells state a number (rate %.4f, 95 %% upper bound "
              "%.4f; level %.2f)\n",
              all_stated, all_cells, rate, upper, alpha);
  CHECK(all_cells == 18000);
  CHECK(upper <= alpha);
}

TEST_CASE("statistics (b): the interval of the standardised change covers it at 1 - alpha",
          "[statistics]") {
  PowerAnalysisOptions options;
  Normals g(7);
  int fewest_covered = 1000, most_covered = 0, most_above = 0;
  for (double d : {0.25, 0.5, 1.0, 2.0})
    for (std::size_t p : {30, 200})
      for (double rho : {0.0, 0.8}) {
        options.paired = rho > 0;
        const double delta = d / std::sqrt(2.0);
        const int sets = 1000;
        int covered = 0, above = 0;
        for (int k = 0; k < sets; ++k) {
          const Pair s = sample(Shape::normal, p, d, rho, g);
          const PowerAnalysis a = analyse_power(s.reference, s.changed, options);
          covered += a.effect_low <= delta && delta <= a.effect_high ? 1 : 0;
          above += a.effect_low > delta ? 1 : 0;
        }
        INFO("d " << d << ", " << p << " replicates, rho " << rho << ": covered " << covered
                  << ", missed from above " << above << " of " << sets);
        CHECK(covered >= 925);
        CHECK(covered <= 975);
        CHECK(above <= 40);  // α/2 = 25 of 1 000, +0.015
        fewest_covered = std::min(fewest_covered, covered);
        most_covered = std::max(most_covered, covered);
        most_above = std::max(most_above, above);
      }
  std::printf("statistics (b): coverage %d-%d of 1000 in 16 configurations, missed from above at "
              "most %d\n",
              fewest_covered, most_covered, most_above);
}

TEST_CASE("statistics (b2): with few strongly correlated pairs a stated n is still rarely short",
          "[statistics]") {
  PowerAnalysisOptions options;
  options.paired = true;
  Normals g(13);
  double worst = 0;
  for (double d : {0.5, 1.0, 1.5})
    for (std::size_t p : {10, 20})
      for (double rho : {0.9, 0.99}) {
        const double delta = d / std::sqrt(2.0);
        const int sets = 4000;
        int short_statements = 0, stated = 0;
        for (int k = 0; k < sets; ++k) {
          const Pair s = sample(Shape::normal, p, d, rho, g);
          const PowerAnalysis a = analyse_power(s.reference, s.changed, options);
          if (!a.crossings_needed) continue;
          ++stated;
          const double n = static_cast<double>(*a.crossings_needed);
          short_statements += phi(std::sqrt(n) * delta) < options.target_auc ? 1 : 0;
        }
        const double rate = static_cast<double>(short_statements) / sets;
        worst = std::max(worst, rate);
        INFO("d " << d << ", " << p << " pairs, rho " << rho << ": " << short_statements
                  << " short of " << stated << " stated in " << sets);
        CHECK(rate <= 0.035);  // α/2 + 0.01
      }
  std::printf("statistics (b2): a stated n too small in at most %.4f of the data sets\n", worst);
}

TEST_CASE("statistics (c): AUC_n and the crossings needed against Phi(d sqrt(n/2))",
          "[statistics]") {
  PowerAnalysisOptions options;  // unpaired, target 0.9, n in 1 2 5 10 20 50 100
  const std::vector<std::size_t>& plan = options.crossings;
  Normals g(11);
  const int sets = 40;
  for (double d : {0.3, 0.5, 1.0, 2.0}) {
    std::size_t exact = 0;  // index in the plan of the closed form's answer
    while (exact < plan.size() &&
           phi(d * std::sqrt(static_cast<double>(plan[exact]) / 2.0)) < options.target_auc)
      ++exact;
    REQUIRE(exact < plan.size());
    std::vector<double> mean_auc(plan.size(), 0.0);
    std::vector<int> supported(plan.size(), 0);
    for (int k = 0; k < sets; ++k) {
      const Pair s = sample(Shape::normal, 5000, d, 0.0, g);
      const PowerAnalysis a = analyse_power(s.reference, s.changed, options);
      for (std::size_t i = 0; i < plan.size(); ++i)
        if (a.points[i].supported) {
          mean_auc[i] += a.points[i].auc;
          ++supported[i];
        }
      INFO("d " << d << ": closed form " << plan[exact] << ", reported "
                << (a.crossings_needed ? std::to_string(*a.crossings_needed) : "none"));
      REQUIRE(a.crossings_needed);
      const auto reported = static_cast<std::size_t>(
          std::find(plan.begin(), plan.end(), *a.crossings_needed) - plan.begin());
      CHECK((reported == exact || reported == exact + 1));
    }
    // One data set's AUC_n has a sampling error of √n φ(√n δ)/√5000 (0.016 at d = 0.3, n = 20);
    // the mean of 40 is within 0.005 of the closed form (3 standard errors).
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (supported[i] < sets) continue;  // the n the data of this d support in every set
      const double closed = phi(d * std::sqrt(static_cast<double>(plan[i]) / 2.0));
      INFO("d " << d << ", n " << plan[i]);
      CHECK(std::abs(mean_auc[i] / sets - closed) <= 0.005);
    }
  }
}

TEST_CASE("statistics (d): the rank AUC and its interval against an independent computation",
          "[statistics]") {
  Normals g(3);
  for (bool paired : {false, true}) {
    // Integer data: many ties.
    std::vector<double> r, c;
    for (int i = 0; i < 57; ++i) {
      r.push_back(std::floor(3 * g.uniform() * 4));
      c.push_back(std::floor(3 * g.uniform() * 4 + 1));
    }
    PowerAnalysisOptions options;
    options.paired = paired;
    const PowerAnalysis a = analyse_power(r, c, options);
    // Pair by pair.
    const std::size_t m = r.size(), k = c.size();
    std::vector<double> v10(k, 0.0), v01(m, 0.0);
    double wins = 0;
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < k; ++j) {
        const double w = c[j] > r[i] ? 1.0 : (c[j] == r[i] ? 0.5 : 0.0);
        wins += w;
        v10[j] += w / static_cast<double>(m);
        v01[i] += w / static_cast<double>(k);
      }
    const double auc = wins / static_cast<double>(m * k);
    CHECK(a.auc_rank == auc);
    const auto var = [](const std::vector<double>& x) {
      double mean = 0, sum = 0;
      for (double v : x) mean += v / static_cast<double>(x.size());
      for (double v : x) sum += (v - mean) * (v - mean);
      return sum / static_cast<double>(x.size() - 1);
    };
    double variance = var(v10) / static_cast<double>(k) + var(v01) / static_cast<double>(m);
    if (paired) {
      std::vector<double> sum(m);
      for (std::size_t i = 0; i < m; ++i) sum[i] = v10[i] + v01[i];
      variance = var(sum) / static_cast<double>(m);
    }
    const double z = 1.959963984540054;
    CHECK(a.auc_rank_low == Approx(std::max(0.0, auc - z * std::sqrt(variance))).margin(1e-12));
    CHECK(a.auc_rank_high == Approx(std::min(1.0, auc + z * std::sqrt(variance))).margin(1e-12));
  }
  // Coverage of the exact AUC of two normal populations.
  PowerAnalysisOptions options;
  for (double d : {0.5, 1.5}) {
    const double exact = phi(d / std::sqrt(2.0));
    int covered = 0;
    for (int k = 0; k < 1000; ++k) {
      const Pair s = sample(Shape::normal, 200, d, 0.0, g);
      const PowerAnalysis a = analyse_power(s.reference, s.changed, options);
      covered += a.auc_rank_low <= exact && exact <= a.auc_rank_high ? 1 : 0;
    }
    INFO("d " << d << ": AUC " << exact << " covered in " << covered << " of 1000");
    CHECK(covered >= 925);
    CHECK(covered <= 975);
  }
}

TEST_CASE("statistics (e): a real null study states no number, the EJ -30 % change is found",
          "[statistics][study]") {
  const std::string vbi = VBI_EXECUTABLE;
  const std::string folder = "statistics_validation_null";
  std::size_t cells = 0, stated = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string out = folder + "/s" + std::to_string(seed);
    run("rm -rf " + out + " && " + vbi +
        " study --vehicle.model half_car --vehicle.start -100 --road.profile iso8608 "
        "--road.class A --road.seed " +
        std::to_string(1000 * seed) + " --study.seed " + std::to_string(seed) +
        " --study.condition bridge.damage --study.levels 'none | none' --study.labels a,b "
        "--study.replicates 30 --study.signals axle1_acc,axle_difference "
        "--study.indicators band_power,rms,peak_frequency "
        "--study.axis.vehicle.speed '15 | 20 | 25' "
        "--study.scatter.vehicle.speed 'normal(0, 0.5)' --out " +
        out + " 2>/dev/null >/dev/null");
    const auto rows = csv_rows(slurp(out + "/answer.csv"));
    REQUIRE(rows.size() == 7);  // header + 6 indicators
    for (std::size_t r = 1; r < rows.size(); ++r) {
      REQUIRE(rows[r].size() == 4);  // indicator + 3 speeds
      for (std::size_t col = 1; col < rows[r].size(); ++col) {
        ++cells;
        stated += is_number(rows[r][col]) ? 1 : 0;
      }
    }
  }
  std::printf("statistics (e): %zu of %zu null cells of the real study state a number\n", stated,
              cells);
  CHECK(cells == 90);
  CHECK(static_cast<double>(stated) <= 0.05 * static_cast<double>(cells));

  const std::string damage = folder + "/damage";
  run("rm -rf " + damage + " && " + vbi + " study --config " VBI_SOURCE_DIR
      "/examples/damage_study.ini --out " + damage + " 2>/dev/null >/dev/null");
  const auto rows = csv_rows(slurp(damage + "/answer.csv"));
  REQUIRE(!rows.empty());
  const auto column = [&](const std::string& name) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), name);
    REQUIRE(it != rows[0].end());
    return static_cast<std::size_t>(it - rows[0].begin());
  };
  const std::size_t at15 = column("vehicle.speed=15 | EJ-30%");
  const std::size_t at25 = column("vehicle.speed=25 | EJ-30%");
  bool found = false;
  for (const auto& row : rows)
    if (row[0] == "bridge_mid_acc_peak_frequency") {
      found = true;
      INFO("15 m/s: " << row[at15] << ", 25 m/s: " << row[at25]);
      CHECK(is_number(row[at15]));
      CHECK(is_number(row[at25]));
    }
  CHECK(found);
  // The damage-study table of the user guide is this study's answer.md (its table part).
  const std::string readme = slurp(VBI_SOURCE_DIR "/docs/guide/studies.md");
  const std::string begin = "<!-- damage-answer:begin", end = "<!-- damage-answer:end -->";
  const auto b = readme.find(begin), e = readme.find(end);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  const std::string in_readme = readme.substr(readme.find('\n', b) + 1,
                                              e - readme.find('\n', b) - 1);
  const std::string answer = slurp(damage + "/answer.md");
  CHECK(in_readme == answer.substr(answer.find("\n\n") + 2));
}
