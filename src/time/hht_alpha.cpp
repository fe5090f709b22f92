#include "vbi/time/hht_alpha.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

AlphaParameters hht_parameters(double alpha) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0))
    throw PreconditionError("hht_parameters", "alpha = " + format_number(alpha),
                            "must satisfy -1/3 <= alpha <= 0 (unconditionally stable, second order)");
  AlphaParameters p;
  p.alpha_m = 0.0;
  p.alpha_f = -alpha;
  p.gamma = 0.5 - alpha;
  p.beta = (1.0 - alpha) * (1.0 - alpha) / 4.0;
  return p;
}

double hht_spectral_radius_at_infinity(double alpha) { return (1.0 + alpha) / (1.0 - alpha); }

}  // namespace vbi
