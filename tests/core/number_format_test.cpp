#include "vbi/core/number_format.hpp"

#include <catch2/catch.hpp>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

std::string shortest(double x) {
  char buffer[vbi::max_shortest_length];
  return std::string(buffer, vbi::write_shortest(buffer, x));
}

std::string library(double x) {
  char buffer[64];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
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

/// Numbers whose text differs from std::to_chars's, or (finite ones) does not read back as
/// the same bits; the first few are kept for the message.
struct Mismatches {
  std::size_t count = 0;
  std::size_t checked = 0;
  std::string first;

  void check(double x) {
    ++checked;
    const std::string text = shortest(x);
    bool ok = text.size() <= vbi::max_shortest_length && text == library(x);
    if (std::isfinite(x)) {
      double back = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), back);
      ok = ok && r.ec == std::errc() && r.ptr == text.data() + text.size() &&
           bits_of(back) == bits_of(x);
    }
    if (ok) return;
    if (count++ < 5) {
      char hex[64];
      std::snprintf(hex, sizeof hex, "%a", x);
      first += std::string(hex) + ": '" + text + "' (std::to_chars '" + library(x) + "'); ";
    }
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
                           5e-324,
                           1e21,
                           1e22,
                           9007199254740992.0,
                           9007199254740993.0,  // not a double: reads as 2^53
                           9007199254740994.0,
                           9007199254740995.0,
                           123456789012345680.0,
                           2.2250738585072011e-308,
                           1.7976931348623157e308,
                           4.9406564584124654e-324,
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
  for (int i = 0; i <= 100000; ++i) v.push_back(static_cast<double>(i));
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

TEST_CASE("write_shortest spells the special numbers and the classics as std::to_chars does",
          "[core][number_format]") {
  // Written out rather than compared: these hold even if the library's text changed.
  CHECK(shortest(0.0) == "0");
  CHECK(shortest(-0.0) == "-0");
  CHECK(shortest(0.1) == "0.1");
  CHECK(shortest(-2.5) == "-2.5");
  CHECK(shortest(1e23) == "1e+23");
  CHECK(shortest(5e-324) == "5e-324");
  CHECK(shortest(DBL_MAX) == "1.7976931348623157e+308");
  CHECK(shortest(DBL_MIN) == "2.2250738585072014e-308");
  CHECK(shortest(-DBL_MIN) == "-2.2250738585072014e-308");  // max_shortest_length characters
  CHECK(shortest(9007199254740993.0) == "9007199254740992");
  CHECK(shortest(1e-5) == "1e-05");
  CHECK(shortest(1e-4) == "1e-04");   // one character shorter than 0.0001
  CHECK(shortest(0.001) == "0.001");  // as long as 1e-03: fixed on a tie
  CHECK(shortest(0.001 * 7) == "0.007");
  CHECK(shortest(0.1 + 0.2) == "0.30000000000000004");
  CHECK(shortest(123456.0) == "123456");
  CHECK(shortest(1e21) == "1e+21");
  CHECK(shortest(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(shortest(-std::numeric_limits<double>::infinity()) == "-inf");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(shortest(nan) == library(nan));
  CHECK(shortest(-nan) == library(-nan));
}

TEST_CASE("write_shortest round-trips and equals std::to_chars on the edge cases",
          "[core][number_format]") {
  Mismatches m;
  for (const double x : edge_cases()) m.check(x);
  INFO(m.first);
  CHECK(m.checked > 200000);
  CHECK(m.count == 0);
}

TEST_CASE("write_shortest round-trips and equals std::to_chars on 10^7 random bit patterns",
          "[core][number_format]") {
  // Every bit pattern, NaNs and infinities included, uniformly; then 10^6 numbers of the
  // magnitudes a history holds (1e-9 ... 1e3, both signs), where the fixed/scientific choice
  // and the leading zeros matter.
  std::mt19937_64 random(20261217);
  Mismatches m;
  for (int i = 0; i < 10000000; ++i) m.check(from_bits(random()));
  std::uniform_real_distribution<double> exponent(-9.0, 3.0);
  for (int i = 0; i < 1000000; ++i) {
    const double x = std::pow(10.0, exponent(random));
    m.check(i % 2 ? x : -x);
  }
  for (int i = 0; i < 100000; ++i) m.check(0.001 * i);  // the times of a history
  INFO(m.first);
  CHECK(m.count == 0);
}
