// Assembly and the lowest 10 modes of large beams (issue: foundation). A 10^5-DOF case is a
// 100-span continuous beam with 500 elements per span: a single span cut that fine would be
// beyond double precision (cond(K) ~ (elements per span)^4).
#include <benchmark/benchmark.h>

#include <string>

#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace {

vbi::BeamSpec many_spans(int n_spans, int elements_per_span) {
  vbi::BeamSpec spec;
  spec.span_lengths.assign(n_spans, 15.0);
  spec.elements_per_span = elements_per_span;
  return spec;
}

void assembly(benchmark::State& state) {
  const vbi::BeamSpec spec = many_spans(static_cast<int>(state.range(0)), 500);
  for (auto _ : state) {
    vbi::BeamStructure beam(spec);
    benchmark::DoNotOptimize(beam.stiffness().nonZeros());
    state.counters["dofs"] = static_cast<double>(beam.n_dofs());
  }
}

void lowest_10_modes(benchmark::State& state) {
  const vbi::BeamStructure beam(many_spans(static_cast<int>(state.range(0)), 500));
  state.counters["dofs"] = static_cast<double>(beam.n_dofs());
  for (auto _ : state) {
    const auto f = vbi::lowest_frequencies_hz(beam.stiffness(), beam.mass(), 10);
    benchmark::DoNotOptimize(f.data());
    state.counters["f1_hz"] = f[0];
  }
}

}  // namespace

// 1, 10, 100 spans x 500 elements: 1 000, 10 000, 100 000 DOFs.
BENCHMARK(assembly)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(lowest_10_modes)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
