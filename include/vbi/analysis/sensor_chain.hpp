#pragma once
/// \file
/// A study's sensors applied to one crossing's record: each measured column anti-alias filtered,
/// resampled to the sensor rate and given its noise (signal/sensor_model), the noise drawn from a
/// stream named by the study seed, the sample and the column, so that the order of the signals
/// does not change it.

#include <cstddef>
#include <string>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/signal_catalogue.hpp"
#include "vbi/analysis/study_plan.hpp"

namespace vbi {

/// The record the signals are taken from: `recorded` itself, its noisy columns replaced in place,
/// when the sensors keep the solver's grid; else a record of its own on the sensor grid (step
/// `sensor_dt` [s] from the first recorded time) holding t and the `measured` columns.
/// `solver_dt` [s] is the recorded step; `catalogue` gives each column's unit.
HistoryTable sensed_record(HistoryTable recorded, const std::vector<std::string>& measured,
                           const SignalCatalogue& catalogue, const SensorSettings& sensors,
                           double solver_dt, double sensor_dt, unsigned long study_seed,
                           std::size_t sample_index);

}  // namespace vbi
