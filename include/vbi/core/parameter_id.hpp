#pragma once
/// \file
/// The user-facing parameters the library itself can find fault with at run time (a cross-field
/// invariant of a spec, a step too large for the bridge's highest mode, a road file too short for
/// the vehicle's path). The library names a parameter by this identity, never by the spelling of
/// its key: io/ owns the keys (docs/interface.md) and maps each identity to the key a user wrote.

namespace vbi {

enum class ParameterId {
  bridge_spans,
  bridge_elements_per_span,
  bridge_damage,
  bridge_mass_damage,
  bridge_stiffness_profile,
  bridge_mass_profile,
  bridge_supports,
  bridge_support_damage,
  output_sensors,  ///< a sensor position or name
  bridge_damping_ratio,
  bridge_damping_modes,
  vehicle_speed,
  vehicle_start,
  vehicle_acceleration,
  vehicle_speed_profile,
  vehicle_axle_offsets,
  vehicle_axle_count,
  vehicle_file,  ///< a multibody vehicle's data (a file or a preset's)
  traffic_models,       ///< the further vehicles of a traffic (traffic.hpp)
  traffic_forces,
  traffic_speeds,
  traffic_starts,
  traffic_start_times,
  traffic_directions,
  traffic_accelerations,
  traffic_headway,
  traffic_count,
  road_psd_level,
  road_n_min,
  road_n_max,
  road_dx,
  road_file,
  road_footprint,
  solver_dt,
  solver_end,
  solver_newmark_beta,
  psd_n_fft,
  output_psd,
  ensemble_signals,
  study_signals,        ///< the signals a study analyses
  study_sampling_rate,  ///< the sensors' sampling rate
  study_anti_alias,     ///< the anti-alias cutoff
};

}  // namespace vbi
