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

/// floor(x) | 1 if x is not an integer, x if it is, for x = cp g / 2^128 with g the table entry
/// (cp < 2^59 + 2^6). Rounding to odd keeps every comparison of x with an even integer exact,
/// and all the comparisons below are with even integers (multiples of 4 and 4s + 2).
/// Why it is exact although g is rounded: g exceeds the true scaled power by at most 1, so the
/// product exceeds x 2^128 by at most cp < 2^60, i.e. the computed fraction is x's plus less
/// than 2^-68. An integer x therefore shows a fraction below 2^-68. A non-integer one never
/// does: for every exponent of a double and every C < 2^55 + 3, the fraction of
/// C 2^q 10^-k is 0 or between 2^-65.4 and 1 - 2^-63.4 (number_format_table.py proves it with
/// the continued-fraction minimum of C N mod D, exactly), so it is neither mistaken for an
/// integer nor carried over into the next one.
inline std::uint64_t round_to_odd(const std::uint64_t g[2], std::uint64_t cp) {
  const uint128 low = static_cast<uint128>(cp) * g[1];
  const uint128 high = static_cast<uint128>(cp) * g[0] + (low >> 64);
  // The fraction, in units of 2^-128: the middle word and the low one; >= 2^60 <=> >= 2^-68.
  const bool fraction =
      (static_cast<std::uint64_t>(high) | (static_cast<std::uint64_t>(low) >> 60)) != 0;
  return static_cast<std::uint64_t>(high >> 64) | (fraction ? 1 : 0);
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

/// Writes x < 10^8 as 8 digits (leading zeros) at p, two at a time without a division: f = floor(x
/// M / 2^20) + 1 with M = ceil(2^52 / 10^6) is x / 10^6 in 32.32 fixed point with 0 < f/2^32 -
/// x/10^6 < 97/2^32, so floor(f 100^j / 2^32) mod 100 is the j-th pair of x: the error times 10^6
/// is below 0.023, less than the distance of x / 10^(6 - 2j) to the next integer (also checked for
/// every x once, when this was written).
inline void write_8_digits(char* p, std::uint32_t x) {
  std::uint64_t f = (static_cast<std::uint64_t>(x) * 4503599628u >> 20) + 1;  // 2^52 / 10^6
  std::memcpy(p, kTwoDigits + 2 * (f >> 32), 2);
  f = (f & 0xffffffffu) * 100;
  std::memcpy(p + 2, kTwoDigits + 2 * (f >> 32), 2);
  f = (f & 0xffffffffu) * 100;
  std::memcpy(p + 4, kTwoDigits + 2 * (f >> 32), 2);
  f = (f & 0xffffffffu) * 100;
  std::memcpy(p + 6, kTwoDigits + 2 * (f >> 32), 2);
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
  if (biased_exponent == 0 && fraction == 0) {  // 0 and -0
    char* out = first;
    if (bits >> 63) *out++ = '-';
    *out++ = '0';
    return out;
  }
  // v = c * 2^q; a subnormal has the exponent of the smallest normal and no hidden bit.
  const bool normal = biased_exponent != 0;
  const std::uint64_t c = normal ? (std::uint64_t{1} << 52) | fraction : fraction;
  const int q = (normal ? biased_exponent : 1) - 1075;
  const Decimal decimal = shortest_decimal(c, q, fraction == 0 && biased_exponent > 1);

  // The digits of d < 10^17: the 17th at 7, two groups of 8 at 8 and 16; the slack after them
  // lets every copy below have a fixed size (a few moves, no call into the C library); what
  // the copies take from it beyond the digits is never kept.
  char digits[24 + 24];
  const auto low = static_cast<std::uint32_t>(decimal.d % 100000000);
  const std::uint64_t high = decimal.d / 100000000;
  write_8_digits(digits + 16, low);
  int begin = 16;
  if (high != 0) {
    write_8_digits(digits + 8, static_cast<std::uint32_t>(high % 100000000));
    digits[7] = static_cast<char>('0' + high / 100000000);
    begin = 7;
  }
  while (digits[begin] == '0') ++begin;
  int end = low == 0 ? 16 : 24;  // trailing zeros belong to the exponent
  while (digits[end - 1] == '0') --end;
  const char* const d = digits + begin;
  const int n = end - begin;
  const int e = decimal.e + (24 - end);  // the number is d * 10^e, d without trailing zeros
  const int exponent10 = e + n - 1;     // of the first digit: d.ddd e exponent10

  // std::to_chars's choice: the shorter of fixed and scientific, fixed on a tie.
  const int abs_exponent10 = exponent10 < 0 ? -exponent10 : exponent10;
  const int scientific_length = n + (n > 1 ? 1 : 0) + 2 + (abs_exponent10 >= 100 ? 3 : 2);
  const int fixed_length = e >= 0 ? n + e : exponent10 >= 0 ? n + 1 : n + 1 - exponent10;

  // The text is put together in `text` and copied out whole: max_shortest_length bytes, of
  // which the caller keeps those up to the returned end.
  char text[64];
  char* t = text;
  if (bits >> 63) *t++ = '-';
  if (fixed_length <= scientific_length) {
    if (e >= 0) {
      // An integer, with at most 5 zeros after its digits (else scientific is shorter). Below
      // 2^53 they are its exact value; above, only its shortest digits padded, and libstdc++
      // writes the exact value instead (1092421614902784425984, not 1092421614902784400000):
      // left to it, they are rare.
      if (e > 0 && biased_exponent >= 1075 + 1) return library_text(first, value);
      std::memcpy(t, d, 17);
      std::memset(t + n, '0', 8);
      t += n + e;
    } else if (exponent10 >= 0) {  // ddd.ddd
      std::memcpy(t, d, 17);
      t += exponent10 + 1;
      *t++ = '.';
      std::memcpy(t, d + exponent10 + 1, 17);
      t += n - (exponent10 + 1);
    } else {  // 0.000ddd, at most 3 zeros after the point (else scientific is shorter)
      *t++ = '0';
      *t++ = '.';
      std::memset(t, '0', 4);
      t += -exponent10 - 1;
      std::memcpy(t, d, 17);
      t += n;
    }
  } else {  // d.ddde+XX
    *t++ = d[0];
    if (n > 1) {
      *t++ = '.';
      std::memcpy(t, d + 1, 16);
      t += n - 1;
    }
    *t++ = 'e';
    *t++ = exponent10 < 0 ? '-' : '+';
    if (abs_exponent10 >= 100) {
      *t++ = static_cast<char>('0' + abs_exponent10 / 100);
      std::memcpy(t, kTwoDigits + 2 * (abs_exponent10 % 100), 2);
    } else {
      std::memcpy(t, kTwoDigits + 2 * abs_exponent10, 2);
    }
    t += 2;
  }
  std::memcpy(first, text, max_shortest_length);
  return first + (t - text);
#else
  return library_text(first, value);
#endif
}

}  // namespace vbi
