#include "vbi/io/study_manifest.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vbi/core/random.hpp"
#include "vbi/core/version.hpp"

namespace vbi {
namespace {
using json = nlohmann::ordered_json;
}  // namespace

std::string plan_hash(const std::string& plan_json) {
  // Canonical: parsed and dumped again, so that the plan text's layout does not matter.
  const json plan = json::parse(plan_json, nullptr, false);
  const std::string text = (plan.is_discarded() ? plan_json : plan.dump()) + "\n" + version_string;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  return hex;
}

std::string index_ranges(const std::vector<std::size_t>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(v[i]);
    if (j > i) out += "-" + std::to_string(v[j]);
    i = j + 1;
  }
  return out;
}

std::string manifest_json(const StudyManifest& m) {
  json j;
  j["program"] = "vbi";
  j["version"] = version_string;
  j["git_commit"] = git_commit();
  j["plan_hash"] = m.plan_hash;
  j["study_seed"] = m.study_seed;
  j["road_seed"] = m.road_seed;
  j["selection"] = m.selection;
  j["n_samples_planned"] = m.n_samples_planned;
  j["n_selected"] = m.n_selected;
  j["n_done"] = m.n_done;
  j["n_ok"] = m.n_ok;
  j["n_failed"] = m.n_failed;
  j["failed_indices"] = index_ranges(m.failed);
  j["missing_indices"] = index_ranges(m.missing);
  j["interrupted"] = m.interrupted;
  j["ranks"] = m.n_ranks;
  j["threads_per_rank"] = m.n_threads;
  j["hosts"] = m.hosts;
  j["wall_time_s"] = m.wall_time_s;
  j["cpu_time_s"] = m.cpu_time_s;
  if (!m.merged_from.empty()) j["merged_from"] = m.merged_from;
  return j.dump(2) + "\n";
}

ManifestIdentity read_manifest_identity(const std::string& folder) {
  ManifestIdentity id;
  std::ifstream in(std::filesystem::path(folder) / "manifest.json");
  if (!in) return id;
  std::stringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("plan_hash") ||
      !j["plan_hash"].is_string() || !j.contains("version") || !j["version"].is_string())
    return id;
  id.plan_hash = j["plan_hash"].get<std::string>();
  id.version = j["version"].get<std::string>();
  id.found = true;
  return id;
}

}  // namespace vbi
