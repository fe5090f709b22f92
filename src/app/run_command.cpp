// `vbi run`: one crossing -> out/history.csv and out/run.json (written atomically, run.json last,
// so a failed run leaves no half-written file).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "run_limits.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/signal_catalogue.hpp"
#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_manifest.hpp"

namespace vbi::app {

int run_crossing_command(const CommandLine& cl) {
  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  const RunParameters parameters = read_parameters(config);
  const Scenario scenario = to_scenario(parameters);
  const std::vector<std::string> psd_signals = output_signals(parameters);
  check_run_fits(cl, scenario);
  const auto start = std::chrono::steady_clock::now();
  const Bridge bridge(scenario.beam, scenario.damping);
  SpectralAnalyzer analyzer(parameters.psd, scenario.solver.dt);
  const FrequencyBand band = band_around(bridge.fundamental_frequency_hz(), parameters.psd);
  if (!psd_signals.empty()) analyzer.check_band_resolved(band);
  const double end = crossing_end_time(scenario);
  const auto [x0, x1] = wheel_path(scenario, end);
  const auto road = make_road_profile(scenario.road, x0, x1);
  const CrossingResult result = simulate_crossing(bridge, scenario, *road);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Spectra of the requested signals, computed before anything is written (a bad signal name
  // must not leave a history.csv behind).
  std::vector<std::string> columns{"frequency_hz"};
  columns.insert(columns.end(), psd_signals.begin(), psd_signals.end());
  HistoryTable psd_csv(columns, analyzer.output_frequencies().size());
  BandPowerReport report;
  if (!psd_signals.empty()) {
    const SignalCatalogue catalogue(result.probes);
    const CrossingGeometry geometry = crossing_geometry(scenario);
    std::vector<std::vector<double>> densities;
    report.f_low_hz = band.low_hz;
    report.f_high_hz = band.high_hz;
    for (const std::string& name : psd_signals) {
      const SignalDefinition* signal = catalogue.find(name);
      if (signal == nullptr)
        throw SpecError(ParameterId::output_psd, name,
                        "not a signal of this crossing (a history.csv column, or axle_difference "
                        "with two or more axles)");
      const Spectrum& spectrum = analyzer.periodogram(
          extract_signal(result.history, geometry, *signal, scenario.solver.dt));
      densities.push_back(spectrum.density);
      report.values.emplace_back(name, SpectralAnalyzer::band_power(spectrum, band));
    }
    const std::vector<double>& f = analyzer.output_frequencies();
    for (std::size_t k = 0; k < f.size(); ++k) {
      double* row = psd_csv.append_row();
      row[0] = f[k];
      for (std::size_t j = 0; j < densities.size(); ++j) row[1 + j] = densities[j][k];
    }
  }

  std::error_code ec;
  std::filesystem::create_directories(cl.out_dir, ec);
  if (ec) throw InputError("--out", cl.out_dir, "cannot create the output folder: " + ec.message());
  const std::filesystem::path out(cl.out_dir);
  // All or nothing: the three files appear together (run.json last), and a psd.csv of an older
  // run is not left beside this run's history.
  OutputFiles files;
  files.add_csv((out / "history.csv").string(), result.history);
  if (!psd_signals.empty()) files.add_csv((out / "psd.csv").string(), psd_csv);
  files.add_text((out / "run.json").string(),
                 run_manifest_json(config, bridge, result, wall, report));
  files.commit();
  if (psd_signals.empty()) std::filesystem::remove(out / "psd.csv", ec);
  std::cerr << "vbi run: " << result.n_steps << " steps to t = " << result.end_time << " s in "
            << wall * 1e3 << " ms; wrote " << (out / "history.csv").string() << ", run.json\n";
  return 0;
}

}  // namespace vbi::app
