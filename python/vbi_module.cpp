// The extension module `vbi._vbi` (pybind11): `vbi run`, `vbi modes` and `vbi ensemble` in-process,
// with the same keys, the same numbers and the same errors as the command line. The package
// python/vbi/__init__.py turns Python values into the keys' text and these raw results into
// dicts, numpy arrays or DataFrames; this file only runs the library.
//
// Errors: InputError, and SpecError through vbi::with_key, become vbi.InputError (a ValueError
// with .key; its message is the CLI's line, so it starts with the key); NumericalError becomes
// vbi.NumericalError (a RuntimeError with .step and .time). The GIL is released while C++ runs
// and re-acquired only to report a study's progress.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "vbi/analysis/mode_shapes.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/analysis/study_answer.hpp"
#include "vbi/analysis/study_summary.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/version.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/history_store.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_limits.hpp"
#include "vbi/io/run_outputs.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/io/study_runner.hpp"
#include "vbi/structure/beam_structure.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace py = pybind11;

namespace {

using Keys = std::map<std::string, std::string>;

/// The exception types of the module (created in PYBIND11_MODULE, alive as long as the process:
/// plain references, so that nothing is released after the interpreter has gone).
PyObject* input_error_type = nullptr;
PyObject* numerical_error_type = nullptr;

[[noreturn]] void raise_input_error(const vbi::InputError& e) {
  py::object error = py::handle(input_error_type)(e.what());
  error.attr("key") = e.key();
  PyErr_SetObject(input_error_type, error.ptr());
  throw py::error_already_set();
}

[[noreturn]] void raise_numerical_error(const vbi::NumericalError& e) {
  py::object error = py::handle(numerical_error_type)(e.what());
  error.attr("step") = e.step();
  error.attr("time") = e.time();
  PyErr_SetObject(numerical_error_type, error.ptr());
  throw py::error_already_set();
}

/// Runs `work` without the GIL; the library's errors become the module's exceptions (raised with
/// the GIL held again: the release ends with the try block, before the handler runs).
template <class Work>
auto without_gil(Work&& work) -> decltype(work()) {
  try {
    py::gil_scoped_release release;
    return work();
  } catch (const vbi::SpecError& e) {
    raise_input_error(vbi::with_key(e));
  } catch (const vbi::InputError& e) {
    raise_input_error(e);
  } catch (const vbi::NumericalError& e) {
    raise_numerical_error(e);
  }
}

/// The command line's limits (--max-memory GiB, --max-time s, --threads), checked as it checks
/// them; the errors name the Python arguments.
vbi::RunLimits limits(double max_memory_gib, double max_time_s, int threads = 0) {
  vbi::RunLimits out;
  if (!(max_memory_gib > 0.0) || max_memory_gib > 1e6)
    throw vbi::InputError("max_memory", vbi::format_number(max_memory_gib),
                          "must be > 0 and at most 1e6 [GiB]");
  if (!(max_time_s > 0.0))
    throw vbi::InputError("max_time", vbi::format_number(max_time_s), "must be > 0 [s]");
  if (threads < 0 || threads > 4096)
    throw vbi::InputError("threads", std::to_string(threads), "must be 0 (all cores) .. 4096");
  out.max_memory_bytes = max_memory_gib * static_cast<double>(1u << 30);
  out.max_seconds = max_time_s;
  return out;
}

/// The columns of `table` as contiguous 1-D arrays, in column order.
py::dict columns_of(const vbi::HistoryTable& table) {
  py::dict out;
  const std::size_t n = table.n_rows();
  for (std::size_t j = 0; j < table.n_columns(); ++j) {
    py::array_t<double> column(static_cast<py::ssize_t>(n));
    double* data = column.mutable_data();
    for (std::size_t i = 0; i < n; ++i) data[i] = table(i, j);
    out[py::str(table.columns()[j])] = std::move(column);
  }
  return out;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& values) {
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

/// `vbi run`: {"history": {column: array}, "units": {column: unit}, "psd": {column: array} or
/// None, "manifest": run.json text}.
py::dict run(const Keys& keys, const std::optional<std::string>& config_file, double max_memory_gib,
             double max_time_s) {
  vbi::RunOutputs outputs = without_gil([&] {
    const vbi::RunLimits run_limits = limits(max_memory_gib, max_time_s);
    const vbi::Config config = vbi::Config::from_sources(config_file, keys);
    return vbi::with_key_locations(config, [&] {
      return vbi::run_outputs(config, [&run_limits](const vbi::Scenario& scenario) {
        vbi::check_run_fits(run_limits, scenario);
      });
    });
  });
  py::dict units;
  for (const vbi::Probe& p : outputs.result.probes) units[py::str(p.name)] = p.unit;
  py::dict out;
  out["history"] = columns_of(outputs.result.history);
  out["units"] = units;
  out["psd"] = outputs.has_psd ? py::object(columns_of(outputs.psd)) : py::object(py::none());
  out["manifest"] = outputs.manifest;
  return out;
}

/// The bridge of `keys`, checked as `vbi modes` checks it (every key read, the mesh within the
/// limits, `count` modes available).
vbi::BeamStructure modes_bridge(const Keys& keys, int count,
                                const std::optional<std::string>& config_file,
                                double max_memory_gib, double max_time_s) {
  const vbi::RunLimits run_limits = limits(max_memory_gib, max_time_s);
  if (count < 1 || count > 1000000)
    throw vbi::InputError("count", std::to_string(count), "must be 1 .. 1000000");
  const vbi::Config config = vbi::Config::from_sources(config_file, keys);
  // Every key is read and checked like for a run, though the modes are undamped.
  const vbi::Scenario scenario =
      vbi::with_key_locations(config, [&] { return vbi::read_scenario(config); });
  vbi::check_run_fits(run_limits, scenario, 1.0, 0.0);  // the mesh alone
  vbi::BeamStructure beam(scenario.beam);
  if (count > beam.n_dofs())
    throw vbi::InputError("count", std::to_string(count),
                          "the mesh has " + std::to_string(beam.n_dofs()) +
                              " DOFs; ask for at most that many modes");
  return beam;
}

/// `vbi modes`: the lowest `count` natural frequencies of the (undamped) bridge [Hz].
py::array_t<double> modes(const Keys& keys, int count,
                          const std::optional<std::string>& config_file, double max_memory_gib,
                          double max_time_s) {
  const std::vector<double> f = without_gil([&] {
    const vbi::BeamStructure beam =
        modes_bridge(keys, count, config_file, max_memory_gib, max_time_s);
    std::vector<double> f = vbi::lowest_modes(beam, count, false).omega;
    for (double& x : f) x /= 2.0 * M_PI;  // [Hz]
    return f;
  });
  return array_of(f);
}

/// `vbi modes --shapes`: {"frequencies_hz", "modal_mass_kg", "shapes": {column: array}}.
py::dict mode_shapes(const Keys& keys, int count, const std::optional<std::string>& config_file,
                     double max_memory_gib, double max_time_s) {
  struct Outcome {
    std::vector<double> f;
    vbi::ModeShapeTable table;
  };
  const Outcome o = without_gil([&] {
    const vbi::BeamStructure beam =
        modes_bridge(keys, count, config_file, max_memory_gib, max_time_s);
    const vbi::Modes m = vbi::lowest_modes(beam, count, true);
    Outcome out{m.omega, vbi::mode_shape_table(beam, m)};
    for (double& x : out.f) x /= 2.0 * M_PI;  // [Hz]
    return out;
  });
  py::dict out;
  out["frequencies_hz"] = array_of(o.f);
  out["modal_mass_kg"] = array_of(o.table.modal_mass_kg);
  out["shapes"] = columns_of(o.table.shapes);
  return out;
}

/// `vbi ensemble` in memory: {"samples": [(name, unit, type, meaning, storage, values)], "spectra":
/// {column: array or list}, "summary": summary.json text}.
py::dict study(const Keys& keys, int threads, const py::object& progress,
               const std::optional<std::string>& config_file, double max_memory_gib,
               double max_time_s) {
  struct Outcome {
    std::vector<vbi::SampleColumn> columns;
    std::string summary, answer;
    double wall_time_s = 0.0;
    std::vector<double> frequencies;
    std::vector<vbi::PsdQuantiles> psd;
    std::vector<std::string> signals, labels;
    std::vector<std::string> indicators;  ///< the plan's, by name
    /// ensemble.keep_histories: each ok sample's history, by index.
    std::vector<std::pair<std::size_t, std::shared_ptr<const vbi::HistoryTable>>> histories;
  };
  std::optional<py::error_already_set> callback_error;  // set (GIL held) by on_chunk
  std::atomic<bool> stop{false};
  Outcome outcome = without_gil([&] {
    const vbi::RunLimits run_limits = limits(max_memory_gib, max_time_s, threads);
    const vbi::Config config = vbi::Config::from_sources(config_file, keys);
    const vbi::CheckedStudy checked(config, run_limits, threads);
    const vbi::StudyInput& input = checked.input;
    const vbi::Study& study = checked.study;

    const std::size_t total = study.plan().n_samples();
    std::vector<std::size_t> indices(total);
    for (std::size_t i = 0; i < total; ++i) indices[i] = i;
    std::vector<vbi::SampleResult> results;
    results.reserve(total);
    const auto start = std::chrono::steady_clock::now();
    study.run(
        indices, threads,
        [&](std::vector<vbi::SampleResult>& chunk) {
          for (auto& r : chunk) results.push_back(std::move(r));
          py::gil_scoped_acquire gil;
          try {
            // Ctrl-C stops the study after this chunk.
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (!progress.is_none()) progress(results.size(), total);
          } catch (py::error_already_set& e) {
            callback_error.emplace(std::move(e));
            stop.store(true);
          }
        },
        stop);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Outcome o;
    if (callback_error) return o;
    std::sort(
        results.begin(), results.end(),
        [](const vbi::SampleResult& a, const vbi::SampleResult& b) { return a.index < b.index; });
    std::size_t failed = 0;
    for (const auto& r : results) failed += r.status == vbi::SampleStatus::ok ? 0 : 1;
    if (!results.empty() && failed == results.size())
      throw vbi::NumericalError("every sample failed; the first: " + results.front().message);
    const vbi::StudySummary summary = vbi::summarize(study, results, threads);
    o.columns = vbi::sample_columns(study, input, results);
    o.summary = vbi::summary_json(study, summary);
    o.answer = vbi::answer_markdown(study.plan(), vbi::study_answer(study.plan(), summary));
    o.wall_time_s = wall;
    o.frequencies = study.frequency_grid();
    o.psd = summary.psd;
    o.signals = study.plan().signals;
    o.labels = study.plan().condition.labels;
    for (vbi::Indicator k : study.plan().indicators) o.indicators.push_back(vbi::to_string(k));
    for (const auto& r : results)
      if (r.history) o.histories.emplace_back(r.index, r.history);
    return o;
  });
  if (callback_error) {
    callback_error->restore();
    throw py::error_already_set();
  }

  py::list samples;
  for (const vbi::SampleColumn& c : outcome.columns) {
    py::object values;
    switch (c.storage) {
      case vbi::SampleColumn::Storage::text:
        values = py::cast(c.texts);
        break;
      case vbi::SampleColumn::Storage::integer:
        values = array_of(c.integers);
        break;
      case vbi::SampleColumn::Storage::number:
        values = array_of(c.numbers);
        break;
    }
    const char* storage = c.storage == vbi::SampleColumn::Storage::text      ? "text"
                          : c.storage == vbi::SampleColumn::Storage::integer ? "integer"
                                                                             : "number";
    samples.append(py::make_tuple(c.name, c.unit, c.type, c.meaning, storage, values));
  }

  // spectra.csv's long form: one row per (group, condition, signal, frequency).
  const std::size_t n_f = outcome.frequencies.size(), n_rows = outcome.psd.size() * n_f;
  std::vector<std::uint64_t> group;
  std::vector<std::string> condition, signal;
  std::vector<double> frequency, mean, p05, p50, p95;
  for (auto* v : {&frequency, &mean, &p05, &p50, &p95}) v->reserve(n_rows);
  for (const vbi::PsdQuantiles& q : outcome.psd)
    for (std::size_t b = 0; b < n_f; ++b) {
      group.push_back(q.group);
      condition.push_back(outcome.labels[q.level]);
      signal.push_back(outcome.signals[q.signal]);
      frequency.push_back(outcome.frequencies[b]);
      mean.push_back(q.mean[b]);
      p05.push_back(q.p05[b]);
      p50.push_back(q.p50[b]);
      p95.push_back(q.p95[b]);
    }
  py::dict spectra;
  spectra["group"] = array_of(group);
  spectra["condition"] = py::cast(condition);
  spectra["signal"] = py::cast(signal);
  spectra["frequency_hz"] = array_of(frequency);
  spectra["mean"] = array_of(mean);
  spectra["p05"] = array_of(p05);
  spectra["p50"] = array_of(p50);
  spectra["p95"] = array_of(p95);

  py::dict out;
  out["samples"] = samples;
  out["spectra"] = spectra;
  out["summary"] = outcome.summary;
  out["answer"] = outcome.answer;
  out["wall_time_s"] = outcome.wall_time_s;
  py::list indicators;
  for (const std::string& s : outcome.signals)
    for (const std::string& k : outcome.indicators) indicators.append(py::make_tuple(s + "_" + k, s, k));
  out["indicators"] = indicators;
  if (!outcome.histories.empty()) {
    py::dict histories;
    for (const auto& [index, table] : outcome.histories) histories[py::int_(index)] = columns_of(*table);
    out["histories"] = histories;
  }
  return out;
}

/// `vbi study --out DIR [--resume | --overwrite]` in-process, through the same driver
/// (io/study_runner): the folder's files are the command line's. Returns {"interrupted",
/// "n_done", "n_ok", "n_failed", "n_run", "wall_time_s", "notes", "indicators"}; the package
/// reads the outputs from the folder. An exception of `progress`, or Ctrl-C, stops the study after
/// the chunk: what is done is stored and written (manifest.json says interrupted), then the
/// exception is raised.
py::dict study_folder(const Keys& keys, const std::string& out, bool resume, bool overwrite,
                      int threads, const py::object& progress,
                      const std::optional<std::string>& config_file, double max_memory_gib,
                      double max_time_s) {
  struct Outcome {
    vbi::StudyFolderReport report;
    std::vector<std::string> notes;
    std::vector<std::tuple<std::string, std::string, std::string>> indicators;
  };
  std::optional<py::error_already_set> callback_error;  // set (GIL held) by chunk_stored
  std::atomic<bool> stop{false};
  Outcome outcome = without_gil([&] {
    const auto start = std::chrono::steady_clock::now();
    const vbi::RunLimits run_limits = limits(max_memory_gib, max_time_s, threads);
    if (resume && overwrite)
      throw vbi::InputError("overwrite", "True",
                            "cannot be combined with resume=True (continue or replace)");
    const vbi::Config config = vbi::Config::from_sources(config_file, keys);
    const vbi::CheckedStudy checked(config, run_limits, threads);
    const vbi::StudyInput& input = checked.input;
    const vbi::Study& study = checked.study;

    Outcome o;
    for (const std::string& s : study.plan().signals)
      for (vbi::Indicator k : study.plan().indicators)
        o.indicators.emplace_back(s + "_" + vbi::to_string(k), s, vbi::to_string(k));
    vbi::StudyFolderOptions options;
    options.folder = out;
    options.resume = resume;
    options.overwrite = overwrite;
    options.threads = threads;
    options.start = start;
    std::size_t done = 0, total = 0;
    vbi::StudyFolderHooks hooks;
    hooks.note = [&](const std::string& line) { o.notes.push_back(line); };
    hooks.started = [&](std::size_t, std::size_t selected, std::size_t already_done) {
      total = selected;
      done = already_done;
    };
    hooks.chunk_stored = [&](std::size_t n) {
      done += n;
      py::gil_scoped_acquire gil;
      try {
        // Ctrl-C stops the study after this chunk (stored: a resume continues after it).
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!progress.is_none()) progress(done, total);
      } catch (py::error_already_set& e) {
        callback_error.emplace(std::move(e));
        stop.store(true);
      }
    };
    o.report = vbi::run_study_folder(options, config, input, study, stop, hooks);
    if (!stop.load()) vbi::check_some_sample_ok(o.report, out);
    return o;
  });
  if (callback_error) {
    callback_error->restore();
    throw py::error_already_set();
  }
  const vbi::StudyManifest& m = outcome.report.manifest;
  py::dict result;
  result["interrupted"] = m.interrupted;
  result["n_done"] = m.n_done;
  result["n_ok"] = m.n_ok;
  result["n_failed"] = m.n_failed;
  result["n_run"] = outcome.report.n_run;
  result["wall_time_s"] = outcome.report.run_wall_s;
  result["notes"] = py::cast(outcome.notes);
  py::list indicators;
  for (const auto& [name, s, k] : outcome.indicators) indicators.append(py::make_tuple(name, s, k));
  result["indicators"] = indicators;
  return result;
}

/// A kept history of a `vbi study` folder (io/history_store), as columns.
py::dict read_history(const std::string& folder, std::size_t index) {
  const vbi::HistoryTable table = without_gil([&] { return vbi::read_history(folder, index); });
  return columns_of(table);
}

}  // namespace

PYBIND11_MODULE(_vbi, m) {
  m.doc() = "vbi's library in-process (the package vbi wraps it; use that)";
  m.attr("__version__") = vbi::version_string;
  input_error_type = PyErr_NewExceptionWithDoc(
      "vbi.InputError",
      "Bad input, as the command line reports it (exit status 2): the message names the key; "
      ".key is the key.",
      PyExc_ValueError, nullptr);
  numerical_error_type = PyErr_NewExceptionWithDoc(
      "vbi.NumericalError",
      "A numerical failure (exit status 3): .step is the time step (-1 before the time loop), "
      ".time the time [s].",
      PyExc_RuntimeError, nullptr);
  if (input_error_type == nullptr || numerical_error_type == nullptr) throw py::error_already_set();
  m.attr("InputError") = py::handle(input_error_type);
  m.attr("NumericalError") = py::handle(numerical_error_type);

  m.def("run", &run, py::arg("keys"), py::arg("config") = py::none(), py::arg("max_memory") = 8.0,
        py::arg("max_time") = 86400.0, "One crossing of `keys` (key -> text), as `vbi run`.");
  m.def("modes", &modes, py::arg("keys"), py::arg("count") = 6, py::arg("config") = py::none(),
        py::arg("max_memory") = 8.0, py::arg("max_time") = 86400.0,
        "The bridge's lowest natural frequencies [Hz], as `vbi modes`.");
  m.def("mode_shapes", &mode_shapes, py::arg("keys"), py::arg("count") = 6,
        py::arg("config") = py::none(), py::arg("max_memory") = 8.0,
        py::arg("max_time") = 86400.0,
        "Frequencies, modal masses and mode shapes, as `vbi modes --shapes`.");
  m.def("study", &study, py::arg("keys"), py::arg("threads") = 0, py::arg("progress") = py::none(),
        py::arg("config") = py::none(), py::arg("max_memory") = 8.0, py::arg("max_time") = 86400.0,
        "A study of `keys`, as `vbi ensemble`, in memory.");
  m.def("study_folder", &study_folder, py::arg("keys"), py::arg("out"), py::arg("resume") = false,
        py::arg("overwrite") = false, py::arg("threads") = 0, py::arg("progress") = py::none(),
        py::arg("config") = py::none(), py::arg("max_memory") = 8.0,
        py::arg("max_time") = 86400.0,
        "A study of `keys` into the folder `out`, as `vbi study --out`.");
  m.def("read_history", &read_history, py::arg("folder"), py::arg("index"),
        "The kept history of sample `index` of a `vbi study` folder (histories/*.h5): the first "
        "copy that passes its checksum.");
}
