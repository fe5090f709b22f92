#pragma once
/// \file
/// Deterministic random numbers: every draw of a study is a pure function of (study seed, sample
/// index, name of the draw), and of nothing else (not the thread, not the order in which samples
/// run, not the standard library). Everything here is specified to the bit: std::mt19937_64 is
/// fully specified by the standard, and the mappings to [0, 1) and to normal numbers are written
/// out here because std::uniform_real_distribution and std::normal_distribution are
/// implementation-defined. (The normal numbers also go through std::log, std::sin and std::cos,
/// which two math libraries may round differently in the last bit.)

#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

namespace vbi {

/// SplitMix64 (Steele, Lea & Flood 2014): decorrelates (seed, index) into a generator seed.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// 64-bit FNV-1a hash of the bytes of `text` (offset basis 0xcbf29ce484222325, prime
/// 0x100000001b3; Fowler, Noll & Vo): turns the name of a draw into a number. Not a cryptographic
/// hash; it only has to make different names give different streams.
inline std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

/// The seed of the stream of draws called `name` for sample `index` of a study seeded `seed`:
///   splitmix64(splitmix64(splitmix64(seed) ^ index) ^ fnv1a64(name)).
/// Each step goes through the SplitMix64 finaliser, so that neighbouring seeds and indices (0, 1,
/// 2, ...) give unrelated generator seeds, and a new draw added under a new name leaves the
/// streams of the existing names unchanged.
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t index, std::string_view name) {
  return splitmix64(splitmix64(splitmix64(seed) ^ index) ^ fnv1a64(name));
}

/// A uniform number on [0, 1): the top 53 bits of one raw output, times 2^-53 (every value a
/// multiple of 2^-53; as src/road/iso8608.cpp draws its phases).
inline double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

/// Standard normal draws by Box–Muller on the raw 64-bit output, so that the numbers are the same
/// with any standard library (std::normal_distribution is implementation-defined).
/// (The same numbers, bit for bit, as the generator of the first ensemble (vbi 0.1.0) used for the
/// speed scatter: u1 is shifted by half a step onto (0, 1) so that log(u1) is finite; each pair
/// of raw outputs gives two normal numbers, the cosine one first.)
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    have_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace vbi
