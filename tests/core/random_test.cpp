#include "vbi/core/random.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

TEST_CASE("splitmix64 and fnv1a64 give their reference values", "[core][random]") {
  // splitmix64(0) is the first output of the SplitMix64 generator from state 0 (Vigna's
  // splitmix64.c); the FNV-1a values are those of the FNV test suite.
  CHECK(vbi::splitmix64(0) == 0xe220a8397b1dcdafull);
  CHECK(vbi::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(vbi::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(vbi::fnv1a64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("NormalSource draws the numbers of the ensemble's generator, bit for bit",
          "[core][random]") {
  // Produced by the generator of the first ensemble, src/analysis/ensemble.cpp at 8917e1d (the code
  // cut out of it and compiled alone, g++ 12, glibc), printed with %a: exact equality.
  const std::vector<double> seed_1 = {0x1.501709ad7f203p+0, 0x1.841511f1310adp+0,
                                      0x1.4027941db59aep+0, 0x1.5451a939359d2p-3,
                                      0x1.3a806af43fceep+0, -0x1.87b06e3dc6997p-1};
  const std::vector<double> seed_golden = {-0x1.5a7a94e2d753ap-5, -0x1.5bac5dbab3d8bp-3,
                                           -0x1.07a689521b548p+0, 0x1.3ac5459a05cb4p-3,
                                           0x1.34e903bd81d6cp+1,  -0x1.eeb4a88187b11p+0};
  vbi::NormalSource a(1);
  for (const double v : seed_1) CHECK(a() == v);
  vbi::NormalSource b(0x9E3779B97F4A7C15ull);
  for (const double v : seed_golden) CHECK(b() == v);
  CHECK(vbi::splitmix64(1) == 0x910a2dec89025cc1ull);
  CHECK(vbi::splitmix64(42) == 0xbdd732262feb6e95ull);
}

TEST_CASE("NormalSource is standard normal", "[core][random]") {
  // 10^5 draws: the mean scatters by 0.0032, the variance by 0.0045 (√(2/n)); tolerances 5×.
  vbi::NormalSource normal(vbi::stream_seed(1, 0, "test"));
  const int n = 100000;
  double sum = 0.0, sum2 = 0.0;
  int beyond_2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = normal();
    sum += v;
    sum2 += v * v;
    if (std::abs(v) > 2.0) ++beyond_2;
  }
  const double mean = sum / n;
  CHECK(mean == Approx(0.0).margin(0.016));
  CHECK(sum2 / n - mean * mean == Approx(1.0).margin(0.023));
  // P(|z| > 2) = 0.0455, scatter 0.00066: tolerance 0.0033.
  CHECK(static_cast<double>(beyond_2) / n == Approx(0.0455).margin(0.0033));
}

TEST_CASE("uniform01 is the top 53 bits of one output", "[core][random]") {
  std::mt19937_64 engine(5), copy(5);
  for (int i = 0; i < 1000; ++i) {
    const double u = vbi::uniform01(engine);
    CHECK(u == static_cast<double>(copy() >> 11) / 9007199254740992.0);  // 2^53
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
  }
}

TEST_CASE("stream_seed: a pure function that differs by seed, index and name", "[core][random]") {
  const std::uint64_t s = vbi::stream_seed(2024, 7, "speed");
  CHECK(vbi::stream_seed(2024, 7, "speed") == s);
  CHECK(s == vbi::splitmix64(vbi::splitmix64(vbi::splitmix64(2024) ^ 7) ^ vbi::fnv1a64("speed")));
  CHECK(s == 0x0e1a14b89ce63f68ull);  // pinned: a study's draws must not change silently
  CHECK(vbi::stream_seed(2024, 7, "sensor noise") != s);
  CHECK(vbi::stream_seed(2024, 7, "Speed") != s);
  CHECK(vbi::stream_seed(2024, 8, "speed") != s);
  CHECK(vbi::stream_seed(2025, 7, "speed") != s);
  // No collisions over a grid of seeds, indices and names (3 × 1000 × 3 streams).
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed : {0ull, 1ull, 2ull})
    for (std::uint64_t index = 0; index < 1000; ++index)
      for (const char* name : {"speed", "noise", "mass"})
        seen.insert(vbi::stream_seed(seed, index, name));
  CHECK(seen.size() == 9000);
  // Neighbouring indices give unrelated first draws (the first normal numbers of 1000 streams
  // have mean ~0 and variance ~1: mean within 5 × 1/√1000, variance within 5 × √(2/1000)).
  double sum = 0.0, sum2 = 0.0;
  for (std::uint64_t index = 0; index < 1000; ++index) {
    const double v = vbi::NormalSource(vbi::stream_seed(1, index, "speed"))();
    sum += v;
    sum2 += v * v;
  }
  CHECK(sum / 1000 == Approx(0.0).margin(0.16));
  CHECK(sum2 / 1000 == Approx(1.0).margin(0.23));
}
