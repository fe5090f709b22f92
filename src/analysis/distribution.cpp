#include "vbi/analysis/distribution.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/core/random.hpp"

namespace vbi {
namespace {

/// A standard normal from two uniforms (Box–Muller, the cosine branch only: every draw of a
/// distribution starts from a fresh pair, so a rejected draw leaves no spare behind).
double standard_normal(std::mt19937_64& engine) {
  const double u1 = (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = uniform01(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

std::string distribution_problem(const Distribution& d) {
  const bool finite = std::isfinite(d.a) && std::isfinite(d.b);
  if (!finite) return "the parameters must be finite numbers";
  switch (d.kind) {
    case Distribution::Kind::normal:
      return d.b > 0 ? "" : "normal(mean, sd) needs sd > 0";
    case Distribution::Kind::lognormal:
      return d.b > 0 ? "" : "lognormal(mu, sigma) needs sigma > 0";
    case Distribution::Kind::uniform:
      return d.a < d.b ? "" : "uniform(low, high) needs low < high";
    case Distribution::Kind::truncated_normal: {
      if (!(d.b > 0)) return "truncated_normal(mean, sd, low, high) needs sd > 0";
      if (!(std::isfinite(d.low) && std::isfinite(d.high) && d.low < d.high))
        return "truncated_normal(mean, sd, low, high) needs finite low < high";
      const double mass =
          standard_normal_cdf((d.high - d.a) / d.b) - standard_normal_cdf((d.low - d.a) / d.b);
      if (!(mass >= 1e-3))
        return "truncated_normal: [low, high] holds only " + format_number(mass) +
               " of the normal's probability (at least 0.001 is needed)";
      return "";
    }
  }
  return "unknown distribution";
}

double Distribution::draw(std::mt19937_64& engine) const {
  const std::string problem = distribution_problem(*this);
  if (!problem.empty()) throw PreconditionError("Distribution::draw", describe(), problem);
  switch (kind) {
    case Kind::normal:
      return a + b * standard_normal(engine);
    case Kind::lognormal:
      return std::exp(a + b * standard_normal(engine));
    case Kind::uniform:
      return a + (b - a) * uniform01(engine);
    case Kind::truncated_normal:
      // Rejection: exact, and with at least 0.1 % acceptance (validated) it ends quickly.
      for (;;) {
        const double x = a + b * standard_normal(engine);
        if (x >= low && x <= high) return x;
      }
  }
  return a;
}

std::string Distribution::describe() const {
  switch (kind) {
    case Kind::normal:
      return "normal(" + format_number(a) + ", " + format_number(b) + ")";
    case Kind::lognormal:
      return "lognormal(" + format_number(a) + ", " + format_number(b) + ")";
    case Kind::uniform:
      return "uniform(" + format_number(a) + ", " + format_number(b) + ")";
    case Kind::truncated_normal:
      return "truncated_normal(" + format_number(a) + ", " + format_number(b) + ", " +
             format_number(low) + ", " + format_number(high) + ")";
  }
  return "";
}

}  // namespace vbi
