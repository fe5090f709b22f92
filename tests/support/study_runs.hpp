#pragma once
// A study's samples run and gathered in index order, for tests of what a study gives (test
// support only). Study::run delivers chunks in its own road order (Study::road_order).
#include <algorithm>
#include <atomic>
#include <numeric>
#include <vector>

#include "vbi/analysis/study.hpp"

namespace vbi::test {

/// Runs the samples `indices` of `study` on `threads` threads; the results in index order.
inline std::vector<SampleResult> run_samples(const Study& study,
                                             const std::vector<std::size_t>& indices,
                                             int threads) {
  std::vector<SampleResult> results;
  const std::atomic<bool> stop{false};
  study.run(
      indices, threads,
      [&](std::vector<SampleResult>& chunk) {
        for (auto& r : chunk) results.push_back(std::move(r));
      },
      stop);
  std::sort(results.begin(), results.end(),
            [](const SampleResult& a, const SampleResult& b) { return a.index < b.index; });
  return results;
}

/// Every sample of `study` on `threads` threads, in index order.
inline std::vector<SampleResult> run_all(const Study& study, int threads = 2) {
  std::vector<std::size_t> all(study.plan().n_samples());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return run_samples(study, all, threads);
}

}  // namespace vbi::test
