#pragma once
/// \file
/// Every key vbi understands: each declared once beside the spec it sets, in that spec's module,
/// and composed here into RunSpec (src/io/parameter_declarations.cpp); the specs assembled into
/// a Scenario (src/io/parameters.cpp). docs/interface.md lists the keys (its table is generated
/// by `vbi --help-keys=markdown`).

#include <optional>
#include <string>
#include <vector>

#include "vbi/analysis/scenario.hpp"
#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/analysis/study_keys.hpp"
#include "vbi/analysis/study_plan.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/parameter_list.hpp"
#include "vbi/io/bridge_table.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/ensemble_keys.hpp"
#include "vbi/io/traffic_keys.hpp"
#include "vbi/road/road_keys.hpp"
#include "vbi/time/solver_keys.hpp"
#include "vbi/vehicle/vehicle_keys.hpp"

namespace vbi {

/// The specs of one run, each with its keys declared beside it in its own module, composed in
/// help order: what a configuration sets. Defaults are the specs' own.
struct RunSpec {
  BridgeTableKeys bridge_table;  ///< bridge.table, bridge.preset (io/bridge_table.hpp)
  BeamSpec beam;                 ///< bridge.* (structure/beam_keys.hpp)
  RayleighSpec damping;          ///< bridge.damping_ratio, bridge.damping_modes
  VehicleKeys vehicle;           ///< vehicle.* (vehicle/vehicle_keys.hpp)
  /// [vehicle.N] sections, N = 2, 3, ... in order (vehicle.N.*); not with the traffic lists.
  std::vector<FurtherVehicleKeys> further_vehicles;
  TrafficKeys traffic;                  ///< traffic.* (io/traffic_keys.hpp)
  RoadKeys road;                        ///< road.* (road/road_keys.hpp)
  SolverKeys solver;                    ///< solver.* (time/solver_keys.hpp)
  std::vector<std::string> output_psd;  ///< output.psd: the signals of psd.csv (vbi run)
  SensorLayout sensors;                 ///< output.* (recording/sensor_keys.hpp)
  PsdSettings psd;                      ///< psd.* (analysis/psd_keys.hpp)
  EnsembleKeys ensemble;                ///< ensemble.* (io/ensemble_keys.hpp)
  StudyKeys study;                      ///< study.* (analysis/study_keys.hpp)
};

/// Binds every key to its field of `p` (declaration order = help order).
void declare_parameters(ParameterList& list, RunSpec& p);

/// The declarations of the default parameters (for --help and the key tables).
const std::vector<ParameterInfo>& parameter_infos();
/// The number of the further vehicle whose key `key` is ("3" of vehicle.3.speed), or "" for a
/// key of no numbered vehicle.
std::string further_vehicle_number(const std::string& key);
/// `key` with the number of a further vehicle as <n> (vehicle.3.speed -> vehicle.<n>.speed, the
/// spelling of its declaration); any other key as it is.
std::string numbered_vehicle_key(const std::string& key);
/// The declaration of `key` (vehicle.3.speed: that of vehicle.<n>.speed), or nullptr for a key
/// vbi does not declare.
const ParameterInfo* parameter_info(const std::string& key);
/// Every declared key, in declaration order (the candidates of a "did you mean" hint).
std::vector<std::string> declared_keys();
/// The bridge's keys (bridge.*), in declaration order. Each sets only the bridge: the beam and
/// its damping (RunSpec::beam, damping, and the preset and table they come from), so that
/// cells differing only in them drive the same vehicles over the same road (StudyAxis::bridge_only).
std::vector<std::string> bridge_keys();
/// Whether `key` is one of bridge_keys().
bool is_bridge_key(const std::string& key);

/// The keys of `config` parsed into typed fields (every range checked). Throws InputError.
RunSpec read_parameters(const Config& config);

/// Every key with its value (given or default) as text, in declaration order (run.json).
std::vector<std::pair<std::string, std::string>> resolved_keys(const Config& config);

/// The InputError a user sees for `error`.
InputError with_key(const SpecError& error);
/// `error` about a further vehicle's traffic.* list entry ("traffic.starts = 'vehicle 3: -5'")
/// as the key `config` gave it in, vehicle.3.start, where vehicle 3 is a [vehicle.3] section;
/// any other error as it is.
SpecError as_written(const SpecError& error, const Config& config);

/// `body()`, with the config file and line of its key put in front of an InputError or SpecError it
/// throws ("examples/a.ini:12: bridge.spans = '-3': ..."; Config::located). For the commands that
/// read a configuration and then build from it.
template <class Body>
auto with_key_locations(const Config& config, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const SpecError& error) {
    throw config.located(with_key(as_written(error, config)));
  } catch (const InputError& error) {
    throw config.located(error);
  }
}

/// The typed scenario of one crossing (reads a road file). Throws InputError naming the key.
Scenario to_scenario(const RunSpec& p);
/// The `vehicle.*` keys applied to the preset `model` (a vehicle, not moving_force).
VehicleSpec to_vehicle(const RunSpec& p, const std::string& model);
/// The further vehicles of `p` as sections: its [vehicle.N] sections, or the entries of the
/// traffic.* lists (their shorthand), the first traffic.count of them. Throws InputError naming
/// the key (a list of another length, the lists beside a section).
std::vector<FurtherVehicleKeys> further_vehicles(const RunSpec& p);
/// How many [vehicle.N] sections `config` has (N = 2, 3, ... without a gap). Throws InputError
/// naming the key for vehicle.1.* or a gap.
std::size_t vehicle_section_count(const Config& config);
/// The further vehicles of the traffic.* keys (empty: none), for a scenario whose vehicle 1 is
/// `vehicle1` moving as `motion1` (its speed at t = 0 resolved) on a bridge of length
/// `bridge_length` [m]. Throws InputError naming the key.
std::vector<TrafficMember> to_traffic(const RunSpec& p, const Load& vehicle1,
                                      const VehicleMotion& motion1, double bridge_length);
/// The signals of output.psd.
std::vector<std::string> output_signals(const RunSpec& p);
/// The same, reusing `reuse_road`'s road source when the road keys of `p` are those it was made
/// from (a measured file is read once, not once per cell or sample).
Scenario to_scenario(const RunSpec& p, const RoadSpec& reuse_road);
/// Whether `key` is an open study key (`study.axis.<key>`, `study.draw.<key>`, ...).
bool is_open_study_key(const std::string& key);

/// Why `key` has no effect on the crossing of `p`, and what to set so that it has one ("road.class
/// has no effect on a smooth road (road.profile = smooth); set road.profile = iso8608" without the
/// key); empty if it has one (or may have). Declared once beside the keys
/// (parameter_declarations.cpp), for the study's axes, condition and draws.
std::string key_without_effect(const std::string& key, const RunSpec& p);
/// The keys whose values decide whether `key` has an effect (a draw over one of them can give it
/// one).
std::vector<std::string> keys_deciding_effect(const std::string& key);

/// read_parameters + to_scenario.
Scenario read_scenario(const Config& config);

/// The key table as markdown (| key | unit | default | allowed | meaning |), and the vehicle
/// presets' values; what `vbi --help-keys=markdown` prints.
std::string parameter_table_markdown();

}  // namespace vbi
