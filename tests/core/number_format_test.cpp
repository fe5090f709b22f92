#include "vbi/core/number_format.hpp"

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

// The checks below read texts back with the C library's strtod and take exact decimal digits
// from its printf, so they do not lean on the std::to_chars they test.

namespace {

/// write_shortest's text, written into a larger buffer whose bytes past max_shortest_length
/// must stay untouched.
std::string shortest(double x) {
  constexpr char guard = '#';
  char buffer[vbi::max_shortest_length + 8];
  std::memset(buffer, guard, sizeof buffer);
  char* end = vbi::write_shortest(buffer, x);
  for (std::size_t i = vbi::max_shortest_length; i < sizeof buffer; ++i)
    if (buffer[i] != guard) return "(wrote past max_shortest_length)";
  return std::string(buffer, static_cast<std::size_t>(end - buffer));
}

std::uint64_t bits_of(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

double from_bits(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

/// Whether the whole of `text` reads back (strtod) as exactly the bits of `x`.
bool reads_back_as(const std::string& text, double x) {
  char* end = nullptr;
  const double back = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && bits_of(back) == bits_of(x);
}

/// A text taken apart: its significant digits (leading and trailing zeros dropped), the
/// decimal exponent of the first of them, and its notation.
struct Spelling {
  int digits = 0;
  int exponent10 = 0;
  bool scientific = false;
  bool has_point = false;
  std::size_t length = 0;  ///< without the sign
};

Spelling spelling_of(const std::string& text) {
  Spelling s;
  std::size_t i = text[0] == '-' ? 1 : 0;
  s.length = text.size() - i;
  const std::size_t e = text.find('e');
  s.scientific = e != std::string::npos;
  const std::string mantissa = text.substr(i, (s.scientific ? e : text.size()) - i);
  const std::size_t point = mantissa.find('.');
  s.has_point = point != std::string::npos;
  const int integer_digits = static_cast<int>(s.has_point ? point : mantissa.size());
  std::string digits;
  for (const char c : mantissa)
    if (c != '.') digits += c;
  const std::size_t first = digits.find_first_not_of('0');
  const std::size_t last = digits.find_last_not_of('0');
  s.digits = static_cast<int>(last - first + 1);
  s.exponent10 = integer_digits - 1 - static_cast<int>(first) +
                 (s.scientific ? std::atoi(text.c_str() + e + 1) : 0);
  return s;
}

/// The two decimals of `m` significant digits next to |x|, below and above it (x not zero,
/// finite): its exact decimal expansion (a double has at most 767 significant digits, printf
/// writes them exactly) cut after m digits, and that plus one unit in the last digit.
std::vector<std::string> neighbours(double x, int m) {
  char exact[800];
  std::snprintf(exact, sizeof exact, "%.770e", std::fabs(x));
  std::string digits(1, exact[0]);
  digits.append(exact + 2, static_cast<std::size_t>(m - 1));
  const int exponent10 = std::atoi(std::strchr(exact, 'e') + 1);
  const std::string scale = "e" + std::to_string(exponent10 - (m - 1));
  std::string up = digits;
  int k = m - 1;
  while (k >= 0 && up[static_cast<std::size_t>(k)] == '9') up[static_cast<std::size_t>(k--)] = '0';
  if (k < 0)
    up.insert(up.begin(), '1');
  else
    ++up[static_cast<std::size_t>(k)];
  const std::string sign = x < 0 ? "-" : "";
  return {sign + digits + scale, sign + up + scale};
}

/// Numbers whose text does not read back as the same bits, is longer than max_shortest_length,
/// or (with `check_shortness`) could be shorter; the first few are kept for the message.
struct Failures {
  bool check_shortness = false;
  std::size_t count = 0;
  std::size_t checked = 0;
  std::string first;

  void fail(double x, const std::string& text, const std::string& why) {
    if (count++ >= 5) return;
    char hex[64];
    std::snprintf(hex, sizeof hex, "%a", x);
    first += std::string(hex) + ": '" + text + "' " + why + "; ";
  }

  void check(double x) {
    ++checked;
    const std::string text = shortest(x);
    if (text.size() > vbi::max_shortest_length) return fail(x, text, "too long");
    if (!std::isfinite(x)) {
      const char* expected =
          std::isnan(x) ? (std::signbit(x) ? "-nan" : "nan") : (x < 0 ? "-inf" : "inf");
      if (text != expected) fail(x, text, std::string("is not ") + expected);
      return;
    }
    if (!reads_back_as(text, x)) return fail(x, text, "does not read back");
    if (x == 0.0) {
      if (text != (std::signbit(x) ? "-0" : "0")) fail(x, text, "is not 0 or -0");
      return;
    }
    if (check_shortness) check_shorter_does_not_read_back(x, text);
  }

  /// Every text of fewer significant digits lies at least as far from x as one of the two
  /// neighbours of x with one digit fewer, so it is enough that neither of those reads back.
  void check_shorter_does_not_read_back(double x, const std::string& text) {
    const Spelling s = spelling_of(text);
    if (!s.scientific && !s.has_point && std::fabs(x) >= 0x1p53) {
      // An integer from 2^53 on, written as its exact value: as long as its shortest digits
      // padded with zeros. A shorter text would be scientific with at most length - 6 digits.
      char exact[400];
      std::snprintf(exact, sizeof exact, "%.0f", x);
      if (text != exact) return fail(x, text, std::string("is not the exact integer ") + exact);
      const int m = static_cast<int>(s.length) - 6;
      for (const std::string& t : neighbours(x, m))
        if (reads_back_as(t, x)) return fail(x, text, "is longer than '" + t + "'");
      return;
    }
    if (s.digits > 1)
      for (const std::string& t : neighbours(x, s.digits - 1))
        if (reads_back_as(t, x)) return fail(x, text, "has more digits than '" + t + "'");
    // Of the two spellings of these digits the shorter one, fixed on a tie.
    const int d = s.digits;
    const int e = s.exponent10;
    const int scientific = d + (d > 1 ? 1 : 0) + 2 + (std::abs(e) >= 100 ? 3 : 2);
    const int fixed = e >= d - 1 ? e + 1 : e >= 0 ? d + 1 : d + 1 - e;
    if (s.scientific != (fixed > scientific) ||
        static_cast<int>(s.length) != (fixed > scientific ? scientific : fixed))
      fail(x, text, "is not the shorter of fixed and scientific");
  }
};

/// The edge cases: both signs of zero, the ends of the normal and subnormal ranges, every power
/// of two and of ten a double has, each with its two neighbours, integers around 2^53, and
/// numbers whose shortest digits are famous for going wrong.
std::vector<double> edge_cases() {
  std::vector<double> v = {0.0,
                           -0.0,
                           DBL_MAX,
                           DBL_MIN,
                           DBL_TRUE_MIN,
                           std::nextafter(DBL_MIN, 0.0),  // the largest subnormal
                           0.1,
                           0.2,
                           0.3,
                           1.0 / 3.0,
                           2.0 / 3.0,
                           1e23,
                           1e21,
                           1e22,
                           9007199254740992.0,
                           9007199254740993.0,  // not a double: reads as 2^53
                           123456789012345680.0,
                           2.2250738585072011e-308,
                           0.001,
                           1e-5,
                           1e-4,
                           1e15,
                           1e16,
                           1e17,
                           299792458.0};
  for (int e = -1074; e <= 1023; ++e) v.push_back(std::ldexp(1.0, e));
  for (int e = -323; e <= 308; ++e)  // strtod, not stod: no exception for the subnormal ones
    v.push_back(std::strtod(("1e" + std::to_string(e)).c_str(), nullptr));
  for (int i = 0; i <= 10000; ++i) v.push_back(static_cast<double>(i));
  for (std::int64_t i = -100; i <= 100; ++i)  // exact to 2^53, every second integer above it
    v.push_back(static_cast<double>((std::int64_t{1} << 53) + i));
  for (std::uint64_t u = 1; u <= 1000; ++u) v.push_back(from_bits(u));  // the smallest subnormals
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(std::nextafter(v[i], 0.0));
    v.push_back(std::nextafter(v[i], std::numeric_limits<double>::infinity()));
  }
  const std::size_t with_neighbours = v.size();
  for (std::size_t i = 0; i < with_neighbours; ++i) v.push_back(-v[i]);
  return v;
}

}  // namespace

TEST_CASE("write_shortest spells the special numbers and the classics as the files hold them",
          "[core][number_format]") {
  CHECK(shortest(0.0) == "0");
  CHECK(shortest(-0.0) == "-0");
  CHECK(shortest(0.1) == "0.1");
  CHECK(shortest(-2.5) == "-2.5");
  CHECK(shortest(15.0) == "15");  // an integer has no point
  CHECK(shortest(1e23) == "1e+23");
  CHECK(shortest(5e-324) == "5e-324");
  CHECK(shortest(DBL_MAX) == "1.7976931348623157e+308");
  CHECK(shortest(DBL_MIN) == "2.2250738585072014e-308");
  CHECK(shortest(-DBL_MIN) == "-2.2250738585072014e-308");  // max_shortest_length characters
  CHECK(shortest(9007199254740993.0) == "9007199254740992");
  CHECK(shortest(0x1p70) == "1180591620717411303424");  // past 2^53: the exact integer
  CHECK(shortest(1e-5) == "1e-05");                     // two exponent digits at least
  CHECK(shortest(1e-4) == "1e-04");                     // one character shorter than 0.0001
  CHECK(shortest(0.001) == "0.001");                    // as long as 1e-03: fixed on a tie
  CHECK(shortest(0.001 * 7) == "0.007");
  CHECK(shortest(0.1 + 0.2) == "0.30000000000000004");
  CHECK(shortest(123456.0) == "123456");
  CHECK(shortest(1e21) == "1e+21");
  CHECK(shortest(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(shortest(-std::numeric_limits<double>::infinity()) == "-inf");
  CHECK(shortest(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(shortest(-std::numeric_limits<double>::quiet_NaN()) == "-nan");
}

TEST_CASE("write_shortest round-trips and is shortest on the edge cases", "[core][number_format]") {
  Failures f;
  f.check_shortness = true;
  for (const double x : edge_cases()) f.check(x);
  INFO(f.first);
  CHECK(f.checked > 80000);
  CHECK(f.count == 0);
}

TEST_CASE("write_shortest round-trips on 4 x 10^6 random doubles of every exponent",
          "[core][number_format]") {
  // Every bit pattern uniformly (every exponent alike, NaNs and infinities included), the
  // subnormals, and numbers of the magnitudes a history holds (1e-9 ... 1e3, both signs), where
  // the fixed/scientific choice and the leading zeros matter.
  std::mt19937_64 random(20261217);
  Failures f;
  for (int i = 0; i < 3000000; ++i) f.check(from_bits(random()));
  for (int i = 0; i < 500000; ++i)
    f.check(from_bits(random() & (((std::uint64_t{1} << 52) - 1) | (std::uint64_t{1} << 63))));
  std::uniform_real_distribution<double> exponent(-9.0, 3.0);
  for (int i = 0; i < 500000; ++i) {
    const double x = std::pow(10.0, exponent(random));
    f.check(i % 2 ? x : -x);
  }
  INFO(f.first);
  CHECK(f.checked == 4000000);
  CHECK(f.count == 0);
}

TEST_CASE("write_shortest is shortest on random doubles: no text of fewer digits reads back",
          "[core][number_format]") {
  std::mt19937_64 random(20261218);
  Failures f;
  f.check_shortness = true;
  for (int i = 0; i < 100000; ++i) f.check(from_bits(random()));
  for (int i = 0; i < 20000; ++i)  // subnormals
    f.check(from_bits(random() & (((std::uint64_t{1} << 52) - 1) | (std::uint64_t{1} << 63))));
  std::uniform_real_distribution<double> exponent(-9.0, 3.0);
  for (int i = 0; i < 50000; ++i) {
    const double x = std::pow(10.0, exponent(random));
    f.check(i % 2 ? x : -x);
  }
  for (int i = 0; i < 20000; ++i) f.check(0.001 * i);  // the times of a history
  for (int i = 0; i < 20000; ++i)  // integers from 2^52 to 2^75, most fixed, from 2^53 exact
    f.check(std::ldexp(static_cast<double>((random() >> 11) | (std::uint64_t{1} << 52)),
                       static_cast<int>(random() % 23)));
  INFO(f.first);
  CHECK(f.checked == 210000);
  CHECK(f.count == 0);
}

TEST_CASE("the shortness check catches a text with a digit too many", "[core][number_format]") {
  // The test's own yardstick: 0.1 with a superfluous digit reads back, yet one digit fewer does
  // too; 0.30000000000000004 needs all 17.
  CHECK(reads_back_as("0.10", 0.1));
  CHECK(reads_back_as(neighbours(0.1, 1)[0], 0.1));
  CHECK_FALSE(reads_back_as(neighbours(0.1 + 0.2, 16)[0], 0.1 + 0.2));
  CHECK_FALSE(reads_back_as(neighbours(0.1 + 0.2, 16)[1], 0.1 + 0.2));
  const Spelling s = spelling_of("-1.25e-05");
  CHECK(s.digits == 3);
  CHECK(s.exponent10 == -5);
  CHECK(s.scientific);
  CHECK(s.length == 8);
  CHECK(spelling_of("0.00125").exponent10 == -3);
  CHECK(spelling_of("1200").digits == 2);
  CHECK(spelling_of("1200").exponent10 == 3);
}
