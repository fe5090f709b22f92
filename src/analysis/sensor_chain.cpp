#include "vbi/analysis/sensor_chain.hpp"

#include "vbi/core/random.hpp"

namespace vbi {

HistoryTable sensed_record(HistoryTable recorded, const std::vector<std::string>& measured,
                           const SignalCatalogue& catalogue, const SensorSettings& sensors,
                           double solver_dt, double sensor_dt, unsigned long study_seed,
                           std::size_t sample_index) {
  std::vector<std::vector<double>> columns;  // empty: the column as recorded
  for (const std::string& name : measured) {
    const SensorSpec sensor = sensors.sensor_for(name, catalogue.find(name)->unit);
    const bool noisy = sensor.noise_rms > 0 || sensor.noise_density > 0;
    if (!sensors.resamples() && !noisy) {
      columns.emplace_back();
      continue;
    }
    NormalSource normal(stream_seed(study_seed, sample_index, "noise:" + name));
    columns.push_back(apply_sensor(sensor, recorded.column(name), solver_dt, normal));
  }
  if (!sensors.resamples()) {  // the solver's grid: the noisy columns go back in place
    for (std::size_t k = 0; k < measured.size(); ++k) {
      if (columns[k].empty()) continue;
      const std::size_t col = recorded.column_index(measured[k]);
      for (std::size_t i = 0; i < recorded.n_rows(); ++i) recorded(i, col) = columns[k][i];
    }
    return recorded;
  }
  std::vector<std::string> names{"t"};
  names.insert(names.end(), measured.begin(), measured.end());
  const std::size_t n_rows = columns.empty() ? 0 : columns.front().size();
  HistoryTable sensed(names, n_rows);
  const double t0 = recorded.n_rows() > 0 ? recorded(0, recorded.column_index("t")) : 0.0;
  for (std::size_t i = 0; i < n_rows; ++i) {
    double* row = sensed.append_row();
    row[0] = t0 + static_cast<double>(i) * sensor_dt;
    for (std::size_t k = 0; k < columns.size(); ++k) row[1 + k] = columns[k][i];
  }
  return sensed;
}

}  // namespace vbi
