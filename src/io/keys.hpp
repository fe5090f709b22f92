#pragma once
// The spelling of every key: the only place a key string is written (private to io/; tests
// spell keys as a user would).

namespace vbi {
namespace key {
// bridge
constexpr const char* spans = "bridge.spans";
constexpr const char* elements_per_span = "bridge.elements_per_span";
constexpr const char* youngs_modulus = "bridge.youngs_modulus";
constexpr const char* second_moment = "bridge.second_moment_of_area";
constexpr const char* mass_per_length = "bridge.mass_per_length";
constexpr const char* damping_ratio = "bridge.damping_ratio";
constexpr const char* damping_modes = "bridge.damping_modes";
constexpr const char* damage = "bridge.damage";
constexpr const char* bridge_table = "bridge.table";
constexpr const char* bridge_preset = "bridge.preset";
constexpr const char* supports = "bridge.supports";
constexpr const char* support_damage = "bridge.support_damage";
constexpr const char* mass_damage = "bridge.mass_damage";
constexpr const char* stiffness_profile = "bridge.stiffness_profile";
constexpr const char* mass_profile = "bridge.mass_profile";
// vehicle
constexpr const char* model = "vehicle.model";
constexpr const char* speed = "vehicle.speed";
constexpr const char* start = "vehicle.start";
constexpr const char* acceleration = "vehicle.acceleration";
constexpr const char* speed_profile = "vehicle.speed_profile";
constexpr const char* force = "vehicle.force";
constexpr const char* vehicle_file = "vehicle.file";
constexpr const char* body_mass = "vehicle.body_mass";
constexpr const char* body_pitch_inertia = "vehicle.body_pitch_inertia";
constexpr const char* axle_spacing = "vehicle.axle_spacing";
constexpr const char* axle_offsets = "vehicle.axle_offsets";
constexpr const char* axle_mass = "vehicle.axle_mass";
constexpr const char* suspension_stiffness = "vehicle.suspension_stiffness";
constexpr const char* suspension_damping = "vehicle.suspension_damping";
constexpr const char* tyre_stiffness = "vehicle.tyre_stiffness";
constexpr const char* tyre_damping = "vehicle.tyre_damping";
constexpr const char* gravity = "vehicle.gravity";
// traffic: the further vehicles (vehicle 1 is vehicle.*)
constexpr const char* traffic_models = "traffic.models";
constexpr const char* traffic_forces = "traffic.forces";
constexpr const char* traffic_speeds = "traffic.speeds";
constexpr const char* traffic_starts = "traffic.starts";
constexpr const char* traffic_start_times = "traffic.start_times";
constexpr const char* traffic_directions = "traffic.directions";
constexpr const char* traffic_accelerations = "traffic.accelerations";
constexpr const char* traffic_headway = "traffic.headway";
constexpr const char* traffic_count = "traffic.count";
// road
constexpr const char* profile = "road.profile";
constexpr const char* road_class = "road.class";
constexpr const char* psd_level = "road.psd_level";
constexpr const char* seed = "road.seed";
constexpr const char* n_min = "road.n_min";
constexpr const char* n_max = "road.n_max";
constexpr const char* dx = "road.dx";
constexpr const char* file = "road.file";
constexpr const char* footprint = "road.footprint";
// solver
constexpr const char* integrator = "solver.integrator";
constexpr const char* dt = "solver.dt";
constexpr const char* theta = "solver.theta";
constexpr const char* newmark_beta = "solver.newmark_beta";
constexpr const char* newmark_gamma = "solver.newmark_gamma";
constexpr const char* rtol = "solver.rtol";
constexpr const char* atol = "solver.atol";
constexpr const char* max_order = "solver.max_order";
constexpr const char* end = "solver.end";
// outputs and spectra
constexpr const char* output_psd = "output.psd";
constexpr const char* output_sensors = "output.sensors";
constexpr const char* output_sensor_quantities = "output.sensor_quantities";
constexpr const char* output_fibre_distance = "output.fibre_distance";
constexpr const char* output_under_wheels = "output.under_wheels";
constexpr const char* output_vehicle_dofs = "output.vehicle_dofs";
constexpr const char* output_static_response = "output.static_response";
constexpr const char* psd_window = "psd.window";
constexpr const char* psd_n_fft = "psd.n_fft";
constexpr const char* psd_max_frequency = "psd.max_frequency";
constexpr const char* psd_band_half_width = "psd.band_half_width";
// ensemble
constexpr const char* ensemble_damping_ratios = "ensemble.damping_ratios";
constexpr const char* ensemble_profiles = "ensemble.profiles";
constexpr const char* ensemble_speeds = "ensemble.speeds";
constexpr const char* ensemble_vehicles = "ensemble.vehicles";
constexpr const char* ensemble_road_classes = "ensemble.road_classes";
constexpr const char* ensemble_signals = "ensemble.signals";
constexpr const char* ensemble_noise = "ensemble.noise";
constexpr const char* ensemble_speed_scatter = "ensemble.speed_scatter";
constexpr const char* ensemble_seed = "ensemble.seed";
constexpr const char* ensemble_keep_histories = "ensemble.keep_histories";
constexpr const char* ensemble_history_format = "ensemble.history_format";
constexpr const char* ensemble_history_compression = "ensemble.history_compression";
constexpr const char* ensemble_spectra_compression = "ensemble.spectra_compression";
// study
constexpr const char* study_condition = "study.condition";
constexpr const char* study_levels = "study.levels";
constexpr const char* study_labels = "study.labels";
constexpr const char* study_replicates = "study.replicates";
constexpr const char* study_seed = "study.seed";
constexpr const char* study_signals = "study.signals";
constexpr const char* study_indicators = "study.indicators";
constexpr const char* study_band = "study.band";
constexpr const char* study_search_band = "study.search_band";
constexpr const char* study_sampling_rate = "study.sampling_rate";
constexpr const char* study_anti_alias = "study.anti_alias";
constexpr const char* study_crossings = "study.crossings";
constexpr const char* study_target_auc = "study.target_auc";
constexpr const char* study_false_alarm_rate = "study.false_alarm_rate";
constexpr const char* study_false_detection = "study.false_detection";
// study: open sections, `<prefix><key or signal>` (keys the user names)
constexpr const char* study_axis_prefix = "study.axis.";
constexpr const char* study_draw_prefix = "study.draw.";
constexpr const char* study_scatter_prefix = "study.scatter.";
constexpr const char* study_noise_prefix = "study.noise.";
constexpr const char* study_noise_density_prefix = "study.noise_density.";
inline constexpr const char* open_prefixes[] = {study_axis_prefix, study_draw_prefix,
                                                study_scatter_prefix, study_noise_prefix,
                                                study_noise_density_prefix};
}  // namespace key

}  // namespace vbi
