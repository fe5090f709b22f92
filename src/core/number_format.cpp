#include "vbi/core/number_format.hpp"

#include <charconv>
#include <cstdint>
#include <cstring>

// The digits need the 192-bit product of a 64-bit and a 128-bit integer; without a 128-bit type
// every number goes to std::to_chars (the same text, only slower).
#if defined(__SIZEOF_INT128__)
#define VBI_SHORTEST_SCHUBFACH 1
#else
#define VBI_SHORTEST_SCHUBFACH 0
#endif

namespace vbi {
namespace {

char* library_text(char* first, double value) {
  return std::to_chars(first, first + max_shortest_length, value).ptr;
}

#if VBI_SHORTEST_SCHUBFACH

#include "number_format_table.inc"

__extension__ typedef unsigned __int128 uint128;

/// A decimal d * 10^e: the digits of a double before they are spelled.
struct Decimal {
  std::uint64_t d;
  int e;
};

/// floor(x / 2^n), also for negative x (where >> is implementation-defined before C++20).
constexpr int floor_shift(int x, int n) {
  return x >= 0 ? x >> n : -((-x + (1 << n) - 1) >> n);
}

/// floor(x) | 1 if x is not an integer, x if it is, for x = cp * g / 2^128 with g the 128-bit
/// table entry. Rounding to odd keeps every comparison of x with an even integer exact, and all
/// the comparisons below are with even integers (multiples of 4 and 4s + 2). The low 64 bits of
/// the product are dropped: g exceeds the true power by less than 1 in 2^127, so an integer x
/// comes out with a middle word of 0 or 1 (hence `> 1`); that a non-integer x never comes that
/// close to an integer is the lemma of Giulietti's paper.
inline std::uint64_t round_to_odd(const std::uint64_t g[2], std::uint64_t cp) {
  const uint128 low = static_cast<uint128>(cp) * g[1];
  const uint128 high = static_cast<uint128>(cp) * g[0] + (low >> 64);
  return static_cast<std::uint64_t>(high >> 64) | (static_cast<std::uint64_t>(high) > 1);
}

/// The shortest decimal in the rounding interval of v = c * 2^q, the closest to v of those
/// (an even last digit on a tie); Schubfach (Giulietti 2020). The interval is the set of reals
/// that round to v: half an ulp either side, a quarter below where v is a power of two whose
/// lower neighbour is closer (`lower_closer`); its ends belong to it when c is even, since a
/// reader breaks the tie to the even significand. The result may have trailing zeros.
Decimal shortest_decimal(std::uint64_t c, int q, bool lower_closer) {
  const bool even = c % 2 == 0;
  // 4 v and the two ends of the interval in units of 2^(q-2).
  const std::uint64_t cbl = 4 * c - 2 + (lower_closer ? 1 : 0);
  const std::uint64_t cb = 4 * c;
  const std::uint64_t cbr = 4 * c + 2;
  // k = floor(log10 of the interval's width): 10^k <= width < 10^(k+1), so the interval holds at
  // least one multiple of 10^k and at most one of 10^(k+1). (Integer forms of floor(q log10 2),
  // floor(log10(3/4 2^q)) and floor(e log2 10), checked over every exponent by the table script.)
  const int k = floor_shift(q * 1262611 - (lower_closer ? 524031 : 0), 22);
  const int h = q + floor_shift(-k * 1741647, 19) + 1;  // 1 ... 4
  const std::uint64_t* const g = kPowers[-k - kMinPower];
  // The same three scaled by 10^-k, rounded to odd: vb = 4 v 10^-k.
  const std::uint64_t vbl = round_to_odd(g, cbl << h);
  const std::uint64_t vb = round_to_odd(g, cb << h);
  const std::uint64_t vbr = round_to_odd(g, cbr << h);
  const std::uint64_t lower = vbl + (even ? 0 : 1);
  const std::uint64_t upper = vbr - (even ? 0 : 1);

  const std::uint64_t s = vb / 4;  // floor(v 10^-k)
  if (s >= 10) {
    // One digit fewer: the multiples of 10^(k+1) either side of v; at most one is inside.
    const std::uint64_t sp = s / 10;
    const bool below_inside = lower <= 40 * sp;
    const bool above_inside = 40 * sp + 40 <= upper;
    if (below_inside != above_inside) return {sp + (above_inside ? 1 : 0), k + 1};
  }
  // The multiples of 10^k either side of v; at least one is inside. Both: the closer one.
  const bool below_inside = lower <= 4 * s;
  const bool above_inside = 4 * s + 4 <= upper;
  if (below_inside != above_inside) return {s + (above_inside ? 1 : 0), k};
  const std::uint64_t mid = 4 * s + 2;
  const bool round_up = vb > mid || (vb == mid && (s & 1) != 0);
  return {s + (round_up ? 1 : 0), k};
}

constexpr char kTwoDigits[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// Writes the decimal digits of d so that they end at `end`; returns their start.
inline char* digits_ending_at(char* end, std::uint64_t d) {
  while (d >= 100) {
    const auto pair = static_cast<unsigned>(d % 100);
    d /= 100;
    end -= 2;
    std::memcpy(end, kTwoDigits + 2 * pair, 2);
  }
  if (d >= 10) {
    end -= 2;
    std::memcpy(end, kTwoDigits + 2 * d, 2);
  } else {
    *--end = static_cast<char>('0' + d);
  }
  return end;
}

#endif  // VBI_SHORTEST_SCHUBFACH

}  // namespace

char* write_shortest(char* first, double value) {
#if VBI_SHORTEST_SCHUBFACH
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const int biased_exponent = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased_exponent == 0x7ff) return library_text(first, value);  // nan, inf: its spelling
  char* out = first;
  if (bits >> 63) *out++ = '-';
  if (biased_exponent == 0 && fraction == 0) {
    *out++ = '0';
    return out;
  }
  // v = c * 2^q; a subnormal has the exponent of the smallest normal and no hidden bit.
  const bool normal = biased_exponent != 0;
  const std::uint64_t c = normal ? (std::uint64_t{1} << 52) | fraction : fraction;
  const int q = (normal ? biased_exponent : 1) - 1075;
  Decimal decimal = shortest_decimal(c, q, fraction == 0 && biased_exponent > 1);
  while (decimal.d % 10 == 0) {
    decimal.d /= 10;
    ++decimal.e;
  }

  char digits[20];
  char* const digits_end = digits + sizeof digits;
  const char* const digits_begin = digits_ending_at(digits_end, decimal.d);
  const int n = static_cast<int>(digits_end - digits_begin);
  const int exponent10 = decimal.e + n - 1;  // of the first digit: d.ddd e exponent10

  // std::to_chars's choice: the shorter of fixed and scientific, fixed on a tie.
  const int abs_exponent10 = exponent10 < 0 ? -exponent10 : exponent10;
  const int scientific_length = n + (n > 1 ? 1 : 0) + 2 + (abs_exponent10 >= 100 ? 3 : 2);
  const int fixed_length = decimal.e >= 0      ? n + decimal.e
                           : exponent10 >= 0 ? n + 1
                                             : n + 1 - exponent10;
  if (fixed_length <= scientific_length) {
    if (decimal.e >= 0) {
      // An integer. Below 2^53 the digits and zeros are its exact value; above, they are only
      // its shortest digits padded, and libstdc++ writes the exact value instead
      // (1092421614902784425984, not 1092421614902784400000): left to it, they are rare.
      if (decimal.e > 0 && biased_exponent >= 1075 + 1) return library_text(first, value);
      std::memcpy(out, digits_begin, static_cast<std::size_t>(n));
      out += n;
      std::memset(out, '0', static_cast<std::size_t>(decimal.e));
      return out + decimal.e;
    }
    if (exponent10 >= 0) {  // ddd.ddd
      const auto integer_digits = static_cast<std::size_t>(exponent10 + 1);
      std::memcpy(out, digits_begin, integer_digits);
      out += integer_digits;
      *out++ = '.';
      const std::size_t rest = static_cast<std::size_t>(n) - integer_digits;
      std::memcpy(out, digits_begin + integer_digits, rest);
      return out + rest;
    }
    *out++ = '0';  // 0.000ddd
    *out++ = '.';
    const auto zeros = static_cast<std::size_t>(-exponent10 - 1);
    std::memset(out, '0', zeros);
    out += zeros;
    std::memcpy(out, digits_begin, static_cast<std::size_t>(n));
    return out + n;
  }
  *out++ = digits_begin[0];  // d.ddde+XX
  if (n > 1) {
    *out++ = '.';
    std::memcpy(out, digits_begin + 1, static_cast<std::size_t>(n - 1));
    out += n - 1;
  }
  *out++ = 'e';
  *out++ = exponent10 < 0 ? '-' : '+';
  char exponent_text[4];
  char* const exponent_end = exponent_text + sizeof exponent_text;
  char* exponent_begin = digits_ending_at(exponent_end, static_cast<std::uint64_t>(abs_exponent10));
  if (exponent_end - exponent_begin < 2) *--exponent_begin = '0';
  const auto exponent_digits = static_cast<std::size_t>(exponent_end - exponent_begin);
  std::memcpy(out, exponent_begin, exponent_digits);
  return out + exponent_digits;
#else
  return library_text(first, value);
#endif
}

}  // namespace vbi
