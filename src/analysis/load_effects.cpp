#include "vbi/analysis/load_effects.hpp"

#include <cmath>
#include <limits>

#include "vbi/core/error.hpp"

namespace vbi {

std::vector<ColumnExtremes> column_extremes(const HistoryTable& history,
                                            const std::vector<Probe>& probes) {
  std::vector<ColumnExtremes> out;
  if (history.n_rows() == 0) return out;
  const std::size_t t = history.column_index("t");
  const std::size_t x = history.column_index("x_front");
  const std::vector<std::string>& names = history.columns();
  std::vector<double> peak_magnitude(names.size(), 0.0);
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c == t || c == x) continue;
    ColumnExtremes e;
    e.column = names[c];
    e.unit = c < probes.size() ? probes[c].unit : "";
    std::size_t i_max = 0, i_min = 0;
    for (std::size_t r = 1; r < history.n_rows(); ++r) {
      if (history(r, c) > history(i_max, c)) i_max = r;
      if (history(r, c) < history(i_min, c)) i_min = r;
    }
    e.max = history(i_max, c);
    e.t_at_max_s = history(i_max, t);
    e.x_front_at_max_m = history(i_max, x);
    e.min = history(i_min, c);
    e.t_at_min_s = history(i_min, t);
    e.x_front_at_min_m = history(i_min, x);
    e.dynamic_amplification = std::numeric_limits<double>::quiet_NaN();
    peak_magnitude[c] = std::max(std::abs(e.max), std::abs(e.min));
    out.push_back(e);
  }
  for (ColumnExtremes& e : out) {
    const std::string partner = e.column + "_static";
    if (!history.has_column(partner)) continue;
    const double dynamic = std::max(std::abs(e.max), std::abs(e.min));
    const double quasi_static = peak_magnitude[history.column_index(partner)];
    if (quasi_static > 0.0) e.dynamic_amplification = dynamic / quasi_static;
  }
  return out;
}

std::string extremes_csv(const std::vector<ColumnExtremes>& extremes) {
  std::string out =
      "column,unit,max,t_at_max_s,x_front_at_max_m,min,t_at_min_s,x_front_at_min_m,"
      "dynamic_amplification\n";
  for (const ColumnExtremes& e : extremes) {
    out += e.column + "," + e.unit + "," + format_number(e.max) + "," + format_number(e.t_at_max_s) +
           "," + format_number(e.x_front_at_max_m) + "," + format_number(e.min) + "," +
           format_number(e.t_at_min_s) + "," + format_number(e.x_front_at_min_m) + "," +
           (std::isnan(e.dynamic_amplification) ? std::string()
                                                 : format_number(e.dynamic_amplification)) +
           "\n";
  }
  return out;
}

}  // namespace vbi
