#pragma once
/// \file
/// The distributions a study draws parameters from (a fleet's masses and stiffnesses, a
/// temperature-driven modulus, a scatter of the driven speed), each drawn from its own
/// deterministic stream (core/random.hpp):
///   normal(mean, sd)                     sd > 0
///   truncated_normal(mean, sd, low, high) the normal restricted to [low, high] (by rejection; the
///                                        interval must hold at least 0.1 % of the probability)
///   uniform(low, high)                   low < high
///   lognormal(mu, sigma)                 ln X ~ normal(mu, sigma) (median e^mu), sigma > 0

#include <random>
#include <string>

namespace vbi {

struct Distribution {
  enum class Kind { normal, truncated_normal, uniform, lognormal };
  Kind kind = Kind::normal;
  double a = 0.0;                ///< mean (normal, truncated), low (uniform), mu (lognormal)
  double b = 1.0;                ///< sd (normal, truncated), high (uniform), sigma (lognormal)
  double low = 0.0, high = 0.0;  ///< truncated_normal: the interval

  /// One draw from `engine`. PreconditionError for invalid parameters (see validate_distribution).
  double draw(std::mt19937_64& engine) const;
  /// E.g. "normal(16200, 1500)".
  std::string describe() const;
};

/// The problem with `d`'s parameters, or an empty text if they are valid.
std::string distribution_problem(const Distribution& d);

/// Φ(x), the standard normal distribution function.
double standard_normal_cdf(double x);

}  // namespace vbi
