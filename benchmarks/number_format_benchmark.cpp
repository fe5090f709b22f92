// The number formatter of the output files, vbi::write_shortest (core/number_format: the shortest
// round-trip text, std::to_chars), on a mix shaped like the seed history (751 rows of 12 columns):
// times 0.001 k, front-axle positions 0.02 k, displacements ~1e-4 m, accelerations ~0.1 m/s^2,
// contact forces ~86 kN, road heights ~1e-3 m, with every digit of a computed double (sines of
// irrational arguments) and a few exact zeros, as a history holds. Counter time_per_number (CPU
// time of one number, shown as e.g. 44.4ns). The same benchmark built from another commit
// measures that commit's formatter (benchmarks/README.md, "The number formatter").
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "vbi/core/number_format.hpp"

namespace {

std::vector<double> history_like_numbers() {
  std::vector<double> x;
  for (int k = 0; k <= 750; ++k) {
    const double t = 0.001 * k;
    const double s = std::sin(37.1 * t + 0.3);
    const double c = std::cos(11.7 * t);
    x.push_back(t);
    x.push_back(0.02 * k);
    x.push_back(-1.3e-4 * s * c);          // bridge displacements [m]
    x.push_back(0.21 * std::sin(123.4 * t));  // bridge accelerations [m/s^2]
    x.push_back(-0.9e-4 * s);
    x.push_back(0.15 * c * s);
    x.push_back(2.7e-3 * c);               // body displacement [m]
    x.push_back(k == 0 ? 0.0 : 0.04 * s);  // body acceleration [m/s^2]
    x.push_back(-4.1e-4 * c);              // axle displacement [m]
    x.push_back(1.7 * s * s - 0.8);        // axle acceleration [m/s^2]
    x.push_back(86328.0 + 310.0 * s);      // contact force [N]
    x.push_back(k < 100 ? 0.0 : 1.1e-3 * c);  // road height [m]
  }
  return x;
}

void write_shortest(benchmark::State& state) {
  const std::vector<double> numbers = history_like_numbers();
  char buffer[vbi::max_shortest_length];
  for (auto _ : state) {
    for (const double x : numbers) {
      char* end = vbi::write_shortest(buffer, x);
      benchmark::DoNotOptimize(end);
      benchmark::ClobberMemory();
    }
  }
  state.counters["time_per_number"] = benchmark::Counter(
      static_cast<double>(numbers.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(write_shortest);

}  // namespace

BENCHMARK_MAIN();
