#include "vbi/io/study_folder.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vbi/core/error.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/files.hpp"

namespace vbi {
namespace fs = std::filesystem;

FolderContents folder_contents(const std::string& folder) {
  FolderContents c;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return c;
  const auto add = [](std::string& list, const std::string& name) {
    list += (list.empty() ? "" : ", ") + name;
  };
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const bool journal = name == "journal.jsonl" ||
                         (name.rfind("journal.rank", 0) == 0 && fs::path(name).extension() == ".jsonl");
    if (name == "plan.json" || name == "keys.json" || journal) {
      c.study = true;
      add(c.study_files, name);
    }
    if (journal) {
      // One line a finished sample; a cheap count (no parsing).
      std::ifstream in(fs::path(folder) / name, std::ios::binary);
      c.n_journal_lines += static_cast<std::size_t>(
          std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
    }
    if (name == "run.json" || name == "history.csv") {
      c.run = true;
      add(c.run_files, name);
    }
  }
  return c;
}

std::string study_description(const FolderContents& c) {
  return "holds a study (" + c.study_files + "; " + std::to_string(c.n_journal_lines) +
         " samples done)";
}

void check_new_study_folder(const std::string& folder, const std::string& command,
                            bool overwrite) {
  const FolderContents c = folder_contents(folder);
  if (c.run)
    throw InputError("--out", folder,
                     "holds the outputs of vbi run (" + c.run_files + "); " + command +
                         " does not write beside them: choose another --out");
  if (c.study && !overwrite)
    throw InputError("--out", folder,
                     study_description(c) +
                         (command == "vbi study" ? "; continue it with --resume, replace it with "
                                                   "--overwrite, or choose another --out"
                                                 : "; replace it with --overwrite, or choose "
                                                   "another --out"));
}

void create_folder(const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError("--out", folder, "cannot create the output folder: " + ec.message());
}

void remove_study_files(const std::string& folder) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const bool output =
        name == "journal.jsonl" || name == "samples.csv" || name == "samples.units.json" ||
        name == "spectra.csv" || name == "power.csv" || name == "summary.json" ||
        name == "answer.md" || name == "answer.csv" ||
        name == "histories" || name == "spectra" || name == "manifest.json" ||
        name == "keys.json" || name == "missing_indices.txt" ||
        (name.rfind("journal.rank", 0) == 0 && entry.path().extension() == ".jsonl") ||
        (name.rfind("psd_", 0) == 0 && entry.path().extension() == ".csv");
    if (output) fs::remove_all(entry.path(), ec);
  }
}

void write_keys_file(const std::string& folder, const Config& config) {
  nlohmann::ordered_json keys = nlohmann::ordered_json::object();
  for (const auto& [key, value] : config.given()) keys[key] = value;
  write_file_atomically((fs::path(folder) / "keys.json").string(), keys.dump(2) + "\n");
}

void write_plan_files(const std::string& folder, const std::string& plan_json,
                      const Config& config) {
  write_keys_file(folder, config);
  write_file_atomically((fs::path(folder) / "plan.json").string(), plan_json);
}

Config read_keys_file(const std::string& folder) {
  std::ifstream in(fs::path(folder) / "keys.json");
  if (!in) throw InputError("vbi merge", folder, "holds no keys.json: not a vbi study folder");
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError("vbi merge", folder, "its keys.json is not valid JSON (damaged)");
  std::map<std::string, std::string> keys;
  for (const auto& [key, value] : j.items()) {
    if (!value.is_string())
      throw InputError("vbi merge", folder, "its keys.json holds a value that is not text");
    keys[key] = value.get<std::string>();
  }
  return Config::from_sources(std::nullopt, keys);
}

bool keys_file_gives_plan(const std::string& folder, const std::string& plan_json) {
  try {
    return ensemble_plan_json(read_keys_file(folder)) == plan_json;
  } catch (const std::exception&) {
    return false;  // unreadable, not JSON, an unknown key, a value the keys refuse
  }
}

void count_samples(const CollectedSamples& samples, const std::vector<std::size_t>& selected,
                   StudyManifest& m) {
  m.n_selected = selected.size();
  m.n_done = m.n_ok = m.n_failed = 0;
  m.failed.clear();
  m.missing.clear();
  for (std::size_t i : selected) {
    const SampleStatus s = samples.table.status(i);
    if (s == SampleStatus::pending) {
      m.missing.push_back(i);
      continue;
    }
    ++m.n_done;
    if (s == SampleStatus::ok) {
      ++m.n_ok;
    } else {
      ++m.n_failed;
      m.failed.push_back(i);
    }
  }
}

StudyOutputTexts write_outputs(const std::string& folder, const Study& study,
                               const StudyInput& input, const CollectedSamples& samples,
                               int n_threads, const ProgressCallback& progress) {
  CollectedSpectra spectra(samples, study);
  return write_study_outputs(
      folder, study, input, samples.table,
      [&](std::size_t index, std::size_t signal) { return spectra(index, signal); }, n_threads,
      progress);
}

std::string host_name() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "unknown";
  return host;
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace vbi
