#pragma once
/// \file
/// The extremes of every recorded quantity of a crossing (a load effect's max and min, with the
/// time and the front axle's position at each) and the dynamic amplification factor of each
/// column that has a static counterpart: DAF = max_t |dynamic| / max_t |static|, the static
/// response being that to the same loads at the same positions (`output.static_response`).

#include <string>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/recording/probe.hpp"

namespace vbi {

struct ColumnExtremes {
  std::string column, unit;
  double max = 0.0, t_at_max_s = 0.0, x_front_at_max_m = 0.0;
  double min = 0.0, t_at_min_s = 0.0, x_front_at_min_m = 0.0;
  /// max|column| / max|column_static|; NaN when there is no static column or it is all zero.
  double dynamic_amplification = 0.0;
};

/// One entry per column of `history` but t and x_front, in column order (`probes` give the
/// units). The first row holding the extreme wins a tie.
std::vector<ColumnExtremes> column_extremes(const HistoryTable& history,
                                            const std::vector<Probe>& probes);

/// extremes.csv: column,unit,max,t_at_max_s,x_front_at_max_m,min,t_at_min_s,x_front_at_min_m,
/// dynamic_amplification (empty when undefined).
std::string extremes_csv(const std::vector<ColumnExtremes>& extremes);

}  // namespace vbi
