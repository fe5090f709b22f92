// `vbi run`: one crossing -> out/history.csv and out/run.json (written atomically, run.json last,
// so a failed run leaves no half-written file).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/signals.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/history_table.hpp"
#include "vbi/io/run_manifest.hpp"
#include "vbi/io/scenario.hpp"

namespace vbi::app {

int run_crossing_command(const CommandLine& cl) {
  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  const Scenario scenario = read_scenario(config);
  const std::vector<std::string> psd_signals = config.text_list("output.psd");
  const PsdSettings psd = read_psd_settings(config);
  const auto start = std::chrono::steady_clock::now();
  const Bridge bridge(scenario.beam, scenario.damping);
  if (!psd_signals.empty())
    check_band_resolved(scenario.solver.dt, bridge.fundamental_frequency_hz(), psd);
  const double end = crossing_end_time(scenario);
  const auto [x0, x1] = wheel_path(scenario, end);
  const auto road = make_road_profile(scenario.road, x0, x1);
  const CrossingResult result = simulate_crossing(bridge, scenario, *road);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Spectra of the requested signals, computed before anything is written (a bad signal name
  // must not leave a history.csv behind).
  HistoryTable psd_csv({}, 0);
  BandPowerReport report;
  if (!psd_signals.empty()) {
    const CrossingGeometry geometry = crossing_geometry(scenario);
    psd_csv = psd_table(result.history, geometry, psd_signals, scenario.solver.dt, psd);
    const double f1 = bridge.fundamental_frequency_hz();
    report.f_low_hz = f1 - psd.band_half_width_hz;
    report.f_high_hz = f1 + psd.band_half_width_hz;
    const std::vector<double> p =
        band_powers(result.history, geometry, psd_signals, scenario.solver.dt, psd, f1);
    for (std::size_t i = 0; i < p.size(); ++i) report.values.emplace_back(psd_signals[i], p[i]);
  }

  std::error_code ec;
  std::filesystem::create_directories(cl.out_dir, ec);
  if (ec) throw InputError("--out", cl.out_dir, "cannot create the output folder: " + ec.message());
  const std::filesystem::path out(cl.out_dir);
  write_csv(result.history, (out / "history.csv").string());
  if (!psd_signals.empty()) write_csv(psd_csv, (out / "psd.csv").string());
  write_file_atomically((out / "run.json").string(),
                        run_manifest_json(config, bridge, result, wall, report));
  std::cerr << "vbi run: " << result.n_steps << " steps to t = " << result.end_time << " s in "
            << wall * 1e3 << " ms; wrote " << (out / "history.csv").string() << ", run.json\n";
  return 0;
}

}  // namespace vbi::app
