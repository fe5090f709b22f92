// The memory and output of a study's store and outputs at a size no sampling run here reaches in
// an afternoon (10^6 samples of the seed plan): every sample's scalars and spectra are written
// through the same store a run uses (io/study_store: journal + HDF5, a chunk at a time), with
// synthetic values in place of crossings, then collected and summarised into the outputs as
// `vbi study` does at its end. Prints the peak resident memory after each phase and the sizes.
//   study_store_driver [N = 1000002] [FOLDER = out/benchmarks/study_store]
// benchmarks/README.md, "Studies across machines".
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/io/study_store.hpp"

namespace {

double peak_rss_mib() {  // VmHWM of this process [MiB]
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

std::uintmax_t bytes_in(const std::filesystem::path& p) {
  std::uintmax_t total = 0;
  if (std::filesystem::is_regular_file(p)) return std::filesystem::file_size(p);
  for (const auto& e : std::filesystem::recursive_directory_iterator(p))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000002;
  const std::string folder = argc > 2 ? argv[2] : "out/benchmarks/study_store";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  // The seed plan (benchmarks/study_scaling.sh): six damping levels, half car, class A.
  vbi::Config config;
  config.set("road.profile", "iso8608");
  config.set("vehicle.start", "-5");
  config.set("vehicle.model", "half_car");
  config.set("ensemble.profiles", std::to_string((n + 5) / 6));
  const vbi::StudyInput input = vbi::read_study(config);
  const vbi::Study study = vbi::make_study(input);
  const vbi::StudyPlan& plan = study.plan();
  const std::size_t n_bins = study.frequency_grid().size();
  const double rss_start = peak_rss_mib();
  const auto clock = [] { return std::chrono::steady_clock::now(); };
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  const auto t0 = clock();

  // Phase 1, as the run: chunks of 64 samples appended to the store.
  {
    vbi::StudyStoreWriter store(folder, "main", study);
    std::mt19937_64 engine(1);
    std::lognormal_distribution<double> spread(0.0, 0.3);
    std::vector<vbi::SampleResult> chunk;
    for (std::size_t i = 0; i < plan.n_samples(); ++i) {
      const vbi::SampleCoordinates c = plan.sample(i);
      vbi::SampleResult r;
      r.index = i;
      r.status = vbi::SampleStatus::ok;
      r.driven_speed = 20.0;
      // Indicators fall with the damping level (so the power analysis has a signal to find).
      for (std::size_t q = 0; q < plan.signals.size() * plan.indicators.size(); ++q)
        r.indicators.push_back(spread(engine) / (1.0 + 0.2 * static_cast<double>(c.level)));
      r.psd.resize(plan.signals.size());
      for (std::size_t j = 0; j < plan.signals.size(); ++j) {
        if (!study.applies(j, c.cell)) continue;
        for (std::size_t b = 0; b < n_bins; ++b)
          r.psd[j].push_back(spread(engine) * 1e-3 / (1.0 + static_cast<double>(b)));
      }
      chunk.push_back(std::move(r));
      if (chunk.size() == 64 || i + 1 == plan.n_samples()) {
        store.append(chunk);
        chunk.clear();
      }
    }
  }
  const double rss_run = peak_rss_mib();
  const auto t1 = clock();
  const std::uintmax_t store_bytes = bytes_in(folder);

  // Phase 2, as the end of a run or vbi merge: collect the store, write the outputs.
  const vbi::CollectedSamples samples = vbi::collect_samples({folder}, study, false, false);
  const double rss_collected = peak_rss_mib();
  vbi::CollectedSpectra spectra(samples, study);
  vbi::write_study_outputs(
      folder, study, input, samples.table,
      [&](std::size_t index, std::size_t signal) { return spectra(index, signal); });
  const double rss_outputs = peak_rss_mib();
  const auto t2 = clock();
  std::printf(
      "{\"samples\": %zu, \"bins\": %zu, \"signals\": %zu, \"peak_rss_mib\": {\"start\": %.1f, "
      "\"run\": %.1f, \"collected\": %.1f, \"outputs\": %.1f}, \"wall_s\": {\"store\": %.1f, "
      "\"collect_and_outputs\": %.1f}, \"store_bytes\": %ju, "
      "\"spectra_bytes\": %ju, \"samples_csv_bytes\": %ju}\n",
      plan.n_samples(), n_bins, plan.signals.size(), rss_start, rss_run, rss_collected,
      rss_outputs, seconds(t0, t1), seconds(t1, t2), store_bytes, bytes_in(std::filesystem::path(folder) / "spectra"),
      bytes_in(std::filesystem::path(folder) / "samples.csv"));
  return 0;
}
