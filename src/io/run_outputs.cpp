#include "vbi/io/run_outputs.hpp"

#include <chrono>

#include "vbi/analysis/signal_catalogue.hpp"
#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_manifest.hpp"

namespace vbi {

RunOutputs run_outputs(const Config& config,
                       const std::function<void(const Scenario&)>& before_build) {
  const RunSpec parameters = read_parameters(config);
  // A key given that does nothing in this configuration (road.file on a smooth road, road.class
  // on a measured one, traffic keys without traffic) is a mistake, not a silent no-op.
  for (const auto& [key, value] : config.given())
    if (const std::string why = key_without_effect(key, parameters); !why.empty())
      throw InputError(key, value, why + ", or remove the key");
  const Scenario scenario = to_scenario(parameters);
  const std::vector<std::string> psd_signals = output_signals(parameters);
  if (before_build) before_build(scenario);
  const auto start = std::chrono::steady_clock::now();
  const Bridge bridge(scenario.beam, scenario.damping);
  SpectralAnalyzer analyzer(parameters.psd, scenario.solver.dt);
  const FrequencyBand band = band_around(bridge.fundamental_frequency_hz(), parameters.psd);
  if (!psd_signals.empty()) analyzer.check_band_resolved(band);
  const double end = crossing_end_time(scenario);
  const auto [x0, x1] = wheel_path(scenario, end);
  const auto road = make_road_profile(scenario.road, x0, x1);
  RunOutputs out;
  out.result = simulate_crossing(bridge, scenario, *road);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Spectra of the requested signals.
  std::vector<std::string> columns{"frequency_hz"};
  columns.insert(columns.end(), psd_signals.begin(), psd_signals.end());
  out.psd = HistoryTable(columns, analyzer.output_frequencies().size());
  out.has_psd = !psd_signals.empty();
  BandPowerReport report;
  if (out.has_psd) {
    const SignalCatalogue catalogue(out.result.probes);
    const CrossingGeometry geometry = crossing_geometry(scenario);
    std::vector<std::vector<double>> densities;
    report.f_low_hz = band.low_hz;
    report.f_high_hz = band.high_hz;
    for (const std::string& name : psd_signals) {
      const SignalDefinition* signal = catalogue.find(name);
      if (signal == nullptr)
        throw SpecError("output.psd", name,
                        "not a signal of this crossing (a history.csv column, or axle_difference "
                        "with two or more axles)");
      const Spectrum& spectrum = analyzer.periodogram(
          extract_signal(out.result.history, geometry, *signal, scenario.solver.dt));
      densities.push_back(spectrum.density);
      report.values.emplace_back(name, SpectralAnalyzer::band_power(spectrum, band));
    }
    const std::vector<double>& f = analyzer.output_frequencies();
    for (std::size_t k = 0; k < f.size(); ++k) {
      double* row = out.psd.append_row();
      row[0] = f[k];
      for (std::size_t j = 0; j < densities.size(); ++j) row[1 + j] = densities[j][k];
    }
  }
  out.extremes = column_extremes(out.result.history, out.result.probes);
  out.manifest =
      run_manifest_json(config, bridge, out.result, out.wall_time_s, report, out.extremes, &scenario);
  return out;
}

}  // namespace vbi
