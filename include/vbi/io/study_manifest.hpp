#pragma once
/// \file
/// manifest.json: the provenance of what a study folder holds (docs/interface.md, "Study
/// folders"): program version and git commit, the plan's hash, the seeds, which indices this run
/// was given (all, a part k/N, a list), the hosts, ranks and threads, wall and CPU time, and the
/// samples done, failed and missing. `vbi merge` refuses folders whose plan hash or version
/// differ, and reads the missing and failed samples from the folders themselves (the journals),
/// not from here.

#include <cstdint>
#include <string>
#include <vector>

namespace vbi {

/// 64-bit FNV-1a of the canonical plan text and the program version, as 16 hex digits: two
/// folders of one plan run by one version have the same hash.
std::string plan_hash(const std::string& plan_json);

/// Global indices as compact ranges: "0-4,7,9-12" (what --indices reads).
std::string index_ranges(const std::vector<std::size_t>& sorted_indices);

struct StudyManifest {
  std::string plan_hash, selection = "all";  ///< all | part k/N | indices <ranges>
  std::uint64_t study_seed = 0, road_seed = 0;
  std::size_t n_samples_planned = 0, n_selected = 0, n_done = 0, n_ok = 0, n_failed = 0;
  std::vector<std::size_t> failed, missing;  ///< of the selection, index order
  int n_ranks = 1, n_threads = 0;            ///< threads per rank (0: OpenMP default)
  std::vector<std::string> hosts;            ///< one per rank
  double wall_time_s = 0.0, cpu_time_s = 0.0;  ///< this session (all ranks' CPU)
  bool interrupted = false;
  std::vector<std::string> merged_from;  ///< vbi merge: the folders
};

/// The text of manifest.json (with version and git commit of this program).
std::string manifest_json(const StudyManifest& m);

/// A folder's manifest.json: its plan hash and version ("" when the file is missing or not a
/// manifest).
struct ManifestIdentity {
  std::string plan_hash, version;
  bool found = false;
};
ManifestIdentity read_manifest_identity(const std::string& folder);

}  // namespace vbi
