#include "vbi/io/scenario.hpp"

#include <sstream>

#include "vbi/core/error.hpp"

namespace vbi {

BeamSpec read_beam_spec(const Config& config) {
  BeamSpec spec;
  spec.span_lengths = config.number_list("bridge.spans");
  spec.elements_per_span = static_cast<int>(config.integer("bridge.elements_per_span"));
  spec.youngs_modulus = config.number("bridge.youngs_modulus");
  spec.second_moment_of_area = config.number("bridge.second_moment_of_area");
  spec.mass_per_length = config.number("bridge.mass_per_length");
  for (const std::string& item : config.text_list("bridge.damage")) {
    std::stringstream stream(item);
    std::string part;
    std::vector<double> parts;
    while (std::getline(stream, part, ':')) {
      try {
        parts.push_back(parse_number("bridge.damage", part));
      } catch (const InputError&) {
        parts.clear();
        break;
      }
    }
    if (parts.size() != 3)
      throw InputError("bridge.damage", item, "each range must be x0:x1:factor (numbers, x in m)");
    spec.damage.push_back({parts[0], parts[1], parts[2]});
  }
  validate(spec);
  return spec;
}

RayleighSpec read_rayleigh_spec(const Config& config) {
  RayleighSpec spec;
  spec.damping_ratio = config.number("bridge.damping_ratio");
  std::vector<double> modes;
  try {
    modes = config.number_list("bridge.damping_modes");
  } catch (const InputError&) {
    throw InputError("bridge.damping_modes", config.text("bridge.damping_modes"),
                     "must be two mode numbers i,j (integers >= 1)");
  }
  if (modes.size() != 2 || modes[0] != static_cast<int>(modes[0]) ||
      modes[1] != static_cast<int>(modes[1]))
    throw InputError("bridge.damping_modes", config.text("bridge.damping_modes"),
                     "must be two mode numbers i,j (integers >= 1)");
  spec.mode_i = static_cast<int>(modes[0]);
  spec.mode_j = static_cast<int>(modes[1]);
  validate(spec);
  return spec;
}

SolverSpec read_solver_spec(const Config& config) {
  SolverSpec spec;
  spec.integrator = config.text("solver.integrator");
  spec.dt = config.number("solver.dt");
  spec.theta = config.number("solver.theta");
  spec.newmark_beta = config.number("solver.newmark_beta");
  spec.newmark_gamma = config.number("solver.newmark_gamma");
  spec.ida.rtol = config.number("solver.rtol");
  spec.ida.atol = config.number("solver.atol");
  spec.ida.max_order = static_cast<int>(config.integer("solver.max_order"));
  const std::string end = config.text("solver.end");
  if (end != "exit") {
    try {
      spec.end_time = parse_number("solver.end", end);
    } catch (const InputError&) {
      throw InputError("solver.end", end, "must be 'exit' or a time > 0 [s]");
    }
  }
  validate(spec);
  return spec;
}

std::string read_vehicle_model(const Config& config) {
  const std::string model = config.text("vehicle.model");
  if (model != "moving_force" && model != "quarter_car" && model != "half_car" &&
      model != "multi_axle")
    throw InputError("vehicle.model", model,
                     "must be moving_force, quarter_car, half_car or multi_axle");
  return model;
}

namespace {

/// A per-axle key: one value for every axle, or one per axle.
std::vector<double> per_axle(const Config& config, const std::string& key, std::size_t n_axles) {
  std::vector<double> values = config.number_list(key);
  if (values.size() == 1) values.assign(n_axles, values.front());
  if (values.size() != n_axles)
    throw InputError(key, config.text(key),
                     "give one value or one per axle (" + std::to_string(n_axles) + " axles)");
  return values;
}

}  // namespace

VehicleSpec read_vehicle_spec(const Config& config) {
  const std::string model = read_vehicle_model(config);
  if (model == "moving_force")
    throw std::logic_error("read_vehicle_spec: moving_force has no vehicle");
  VehicleSpec spec;
  spec.body_mass = config.number("vehicle.body_mass");
  spec.body_pitch_inertia = config.number("vehicle.body_pitch_inertia");
  spec.gravity = config.number("vehicle.gravity");
  spec.pitch = model != "quarter_car";
  std::vector<double> offsets;
  if (model == "quarter_car") {
    offsets = {0.0};
  } else if (config.has("vehicle.axle_offsets")) {
    offsets = config.number_list("vehicle.axle_offsets");
  } else if (model == "half_car") {
    const double s = config.number("vehicle.axle_spacing");
    if (!(s > 0.0))
      throw InputError("vehicle.axle_spacing", config.text("vehicle.axle_spacing"),
                       "must be > 0 [m]");
    offsets = {s / 2, -s / 2};
  } else {
    throw InputError("vehicle.axle_offsets", "", "multi_axle needs the list of axle offsets [m]");
  }
  if (model == "half_car" && offsets.size() != 2)
    throw InputError("vehicle.axle_offsets", config.text("vehicle.axle_offsets"),
                     "half_car has two axles; use multi_axle for more");
  if (model == "multi_axle" && offsets.size() < 2)
    throw InputError("vehicle.axle_offsets", config.text("vehicle.axle_offsets"),
                     "multi_axle needs at least two axles");
  const std::size_t n = offsets.size();
  const auto m = per_axle(config, "vehicle.axle_mass", n);
  const auto ks = per_axle(config, "vehicle.suspension_stiffness", n);
  const auto cs = per_axle(config, "vehicle.suspension_damping", n);
  const auto kt = per_axle(config, "vehicle.tyre_stiffness", n);
  const auto ct = per_axle(config, "vehicle.tyre_damping", n);
  for (std::size_t i = 0; i < n; ++i)
    spec.axles.push_back({offsets[i], m[i], ks[i], cs[i], kt[i], ct[i]});
  validate(spec);
  return spec;
}

MovingForce read_moving_force(const Config& config) {
  MovingForce load;
  load.force = config.number("vehicle.force");
  const VehicleMotion motion = read_vehicle_motion(config);
  load.speed = motion.speed;
  load.start = motion.start;
  return load;
}

VehicleMotion read_vehicle_motion(const Config& config) {
  VehicleMotion motion;
  motion.speed = config.number("vehicle.speed");
  if (!(motion.speed > 0.0))
    throw InputError("vehicle.speed", config.text("vehicle.speed"), "must be > 0 [m/s]");
  motion.start = config.number("vehicle.start");
  if (motion.start > 0.0)
    throw InputError("vehicle.start", config.text("vehicle.start"),
                     "the vehicle must start off the bridge: front axle at x <= 0 [m]");
  return motion;
}

RoadSpec read_road_spec(const Config& config) {
  RoadSpec spec;
  spec.profile = config.text("road.profile");
  const std::string road_class = config.text("road.class");
  if (road_class.size() != 1) throw InputError("road.class", road_class, "must be one of A..H");
  spec.iso.psd_level = config.has("road.psd_level") ? config.number("road.psd_level")
                                                    : iso8608_class_level(road_class[0]);
  if (!(spec.iso.psd_level > 0.0))
    throw InputError("road.psd_level", config.text("road.psd_level"), "must be > 0 [m^3]");
  const long seed = config.integer("road.seed");
  if (seed < 0) throw InputError("road.seed", config.text("road.seed"), "must be an integer >= 0");
  spec.iso.seed = static_cast<unsigned long>(seed);
  spec.iso.n_min = config.number("road.n_min");
  spec.iso.n_max = config.number("road.n_max");
  spec.iso.dx = config.number("road.dx");
  if (!(spec.iso.dx > 0.0)) throw InputError("road.dx", config.text("road.dx"), "must be > 0 [m]");
  if (!(spec.iso.n_min > 0.0 && spec.iso.n_min < spec.iso.n_max))
    throw InputError("road.n_min", config.text("road.n_min"),
                     "needs 0 < road.n_min < road.n_max [cycles/m]");
  if (config.has("road.file")) spec.file = config.text("road.file");
  spec.footprint = config.number("road.footprint");
  validate(spec);
  return spec;
}

PsdSettings read_psd_settings(const Config& config) {
  PsdSettings p;
  const std::string window = config.text("psd.window");
  if (window == "hann")
    p.window = Window::hann;
  else if (window == "rectangular")
    p.window = Window::rectangular;
  else
    throw InputError("psd.window", window, "must be hann or rectangular");
  const long n_fft = config.integer("psd.n_fft");
  if (n_fft < 2) throw InputError("psd.n_fft", config.text("psd.n_fft"), "must be an integer >= 2");
  p.n_fft = static_cast<std::size_t>(n_fft);
  p.max_frequency_hz = config.number("psd.max_frequency");
  if (!(p.max_frequency_hz > 0))
    throw InputError("psd.max_frequency", config.text("psd.max_frequency"), "must be > 0 [Hz]");
  p.band_half_width_hz = config.number("psd.band_half_width");
  if (!(p.band_half_width_hz > 0))
    throw InputError("psd.band_half_width", config.text("psd.band_half_width"), "must be > 0 [Hz]");
  return p;
}

Scenario read_scenario(const Config& config) {
  Scenario s;
  s.beam = read_beam_spec(config);
  s.damping = read_rayleigh_spec(config);
  s.model = read_vehicle_model(config);
  s.motion = read_vehicle_motion(config);
  if (s.model == "moving_force")
    s.force = read_moving_force(config);
  else
    s.vehicle = read_vehicle_spec(config);
  s.road = read_road_spec(config);
  s.solver = read_solver_spec(config);
  return s;
}

}  // namespace vbi
