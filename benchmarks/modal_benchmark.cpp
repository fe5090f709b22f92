// Assembly and the lowest 10 modes of large beams (issues: foundation, 15). Two families:
//  * many equal spans of 500 elements (a clustered spectrum: N spans put N modes in one narrow
//    band; 1, 10, 100, 1000 spans = 10^3 .. 10^6 DOFs);
//  * one span cut finer and finer (cond(K) ~ (elements per span)^4: past ~2·10^4 elements the
//    Cholesky path failed; 5·10^3 .. 5·10^5 elements = 10^4 .. 10^6 DOFs), through the
//    stiffness root as `vbi` does.
// The 10^6-DOF cases take ~10 s each: run them with --benchmark_filter when needed.
#include <benchmark/benchmark.h>

#include <string>

#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace {

vbi::BeamSpec spans(int n_spans, int elements_per_span) {
  vbi::BeamSpec spec;
  spec.span_lengths.assign(n_spans, 15.0);
  spec.elements_per_span = elements_per_span;
  return spec;
}

void assembly(benchmark::State& state) {
  const vbi::BeamSpec spec = spans(static_cast<int>(state.range(0)), 500);
  for (auto _ : state) {
    vbi::BeamStructure beam(spec);
    benchmark::DoNotOptimize(beam.stiffness().nonZeros());
    state.counters["dofs"] = static_cast<double>(beam.n_dofs());
  }
}

void modes(benchmark::State& state, const vbi::BeamSpec& spec) {
  const vbi::BeamStructure beam(spec);
  state.counters["dofs"] = static_cast<double>(beam.n_dofs());
  for (auto _ : state) {
    const vbi::Modes m = vbi::lowest_modes(beam, 10, false);
    benchmark::DoNotOptimize(m.omega.data());
    state.counters["f1_hz"] = m.omega[0] / (2.0 * M_PI);
  }
}

void lowest_10_modes(benchmark::State& state) {
  modes(state, spans(static_cast<int>(state.range(0)), 500));
}

void single_span_10_modes(benchmark::State& state) {
  modes(state, spans(1, static_cast<int>(state.range(0))));
}

}  // namespace

BENCHMARK(assembly)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(lowest_10_modes)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(lowest_10_modes)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(single_span_10_modes)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);
BENCHMARK(single_span_10_modes)->Arg(500000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
