#include "vbi/io/config.hpp"

#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vbi/core/error.hpp"

namespace po = boost::program_options;

namespace vbi {

const std::vector<ConfigKey>& config_keys() {
  // A function-local constant table: the one place where keys, defaults and units are written.
  static const std::vector<ConfigKey> keys = {
      // bridge
      {"bridge.spans", "15", "[m]",
       "span lengths, comma list for a continuous beam (intermediate supports pinned)"},
      {"bridge.elements_per_span", "20", "", "Euler-Bernoulli elements per span"},
      {"bridge.youngs_modulus", "3.5e10", "[Pa]", "Young's modulus E"},
      {"bridge.second_moment_of_area", "0.5273", "[m^4]", "second moment of area J"},
      {"bridge.mass_per_length", "28125", "[kg/m]", "mass per unit length mu"},
      {"bridge.damping_ratio", "0.03", "",
       "Rayleigh damping ratio zeta, equal on the two modes below"},
      {"bridge.damping_modes", "1,2", "", "the two modes that get zeta"},
      {"bridge.damage", "", "",
       "x0:x1:factor,... - EJ of every element whose centre lies in [x0, x1] m is multiplied by "
       "factor"},
      // vehicle
      {"vehicle.model", "half_car", "",
       "moving_force, quarter_car, half_car, or multi_axle (rigid body with pitch on the axles of "
       "vehicle.axle_offsets)"},
      {"vehicle.speed", "20", "[m/s]", "constant speed"},
      {"vehicle.start", "0", "[m]",
       "front-axle position at t = 0 (x = 0 is the left support, negative = on the approach road); "
       "the vehicle starts off the bridge"},
      {"vehicle.force", "1e5", "[N]", "moving_force only: the force, downward"},
      {"vehicle.body_mass", "16200", "[kg]", "sprung mass"},
      {"vehicle.body_pitch_inertia", "93000", "[kg m^2]", "half_car / multi_axle pitch inertia"},
      {"vehicle.axle_spacing", "5.5", "[m]",
       "half_car: front-to-rear axle distance, centre of mass midway unless vehicle.axle_offsets "
       "is given"},
      {"vehicle.axle_offsets", "", "[m]",
       "signed distance of each axle ahead of the body's centre of mass, front first (overrides "
       "vehicle.axle_spacing)"},
      {"vehicle.axle_mass", "700", "[kg]",
       "unsprung mass per axle, one value or a list front to rear"},
      {"vehicle.suspension_stiffness", "4e5", "[N/m]", "one value or a list"},
      {"vehicle.suspension_damping", "1e4", "[N s/m]", "one value or a list"},
      {"vehicle.tyre_stiffness", "1.75e6", "[N/m]", "one value or a list"},
      {"vehicle.tyre_damping", "0", "[N s/m]", "one value or a list"},
      {"vehicle.gravity", "9.81", "[m/s^2]", "acceleration of gravity (static axle loads)"},
      // road
      {"road.profile", "smooth", "", "smooth, iso8608 or file"},
      {"road.class", "A", "",
       "ISO 8608 class A-H (geometric-mean G_d(n0) of the class unless road.psd_level is set)"},
      {"road.psd_level", "", "[m^3]", "G_d(n0 = 0.1 cycles/m), overrides the class"},
      {"road.seed", "1", "", "random seed of the profile (std::mt19937_64)"},
      {"road.n_min", "0.01", "[cycles/m]", "lowest spatial frequency of the ISO profile"},
      {"road.n_max", "4", "[cycles/m]", "highest spatial frequency of the ISO profile"},
      {"road.dx", "0.01", "[m]", "sample spacing of the generated or resampled profile"},
      {"road.file", "", "",
       "CSV with header x_m,elevation_m, x in bridge coordinates, linear interpolation"},
      {"road.footprint", "0", "[m]", "tyre-patch moving-average length (0.24 is usual)"},
      // solver
      {"solver.integrator", "wilson", "", "wilson, newmark or ida"},
      {"solver.dt", "0.001", "[s]", "time step (for ida: output interval)"},
      {"solver.theta", "1.420815", "", "Wilson theta (>= 1.366025 for unconditional stability)"},
      {"solver.newmark_beta", "0.25", "", "Newmark beta (0..1)"},
      {"solver.newmark_gamma", "0.5", "", "Newmark gamma (0.5..1)"},
      {"solver.rtol", "1e-8", "", "IDA relative tolerance"},
      {"solver.atol", "1e-12", "", "IDA absolute tolerance [m, m/s]"},
      {"solver.max_order", "5", "", "IDA maximum BDF order (1..5)"},
      {"solver.end", "exit", "[s]", "exit = when the rear axle leaves the bridge, or an end time"},
      // outputs and spectra
      {"output.psd", "", "",
       "signals whose PSD vbi run writes to psd.csv: history columns (e.g. axle1_acc, "
       "bridge_mid_acc) or axle_difference"},
      {"psd.window", "hann", "", "hann or rectangular"},
      {"psd.n_fft", "4096", "",
       "zero-padded DFT length (a common frequency grid for every signal)"},
      {"psd.max_frequency", "60", "[Hz]", "psd.csv rows up to this frequency"},
      {"psd.band_half_width", "1", "[Hz]", "band power = PSD integrated over f1 +- this"},
      // ensemble
      {"ensemble.damping_ratios", "0,0.01,0.02,0.03,0.04,0.05", "",
       "bridge damping levels, ascending; the first is the reference"},
      {"ensemble.profiles", "20", "", "road realisations per damping level (seeds road.seed + i)"},
      {"ensemble.speeds", "", "[m/s]", "nominal speeds (default: vehicle.speed)"},
      {"ensemble.vehicles", "", "",
       "vehicle models, e.g. quarter_car,half_car (default: vehicle.model)"},
      {"ensemble.road_classes", "", "",
       "ISO 8608 classes, e.g. A,B (default: road.class; road.profile = iso8608)"},
      {"ensemble.signals", "", "",
       "signals analysed (default: axle1_acc, and axle_difference for vehicles with two or more "
       "axles)"},
      {"ensemble.noise", "0", "[signal unit]",
       "RMS of white sensor noise added to each measured signal (m/s^2 for accelerations)"},
      {"ensemble.speed_scatter", "0", "[m/s]",
       "RMS scatter of the speed about its nominal value, drawn per sample"},
      {"ensemble.seed", "1", "",
       "base seed of the noise and speed draws (per sample from (seed, index))"},
      {"ensemble.keep_histories", "false", "", "true: also write histories/sample_<index>.csv"},
  };
  return keys;
}

namespace {

const ConfigKey* find_key(const std::string& name) {
  for (const ConfigKey& k : config_keys())
    if (k.name == name) return &k;
  return nullptr;
}

po::options_description key_description() {
  po::options_description desc;
  for (const ConfigKey& k : config_keys())
    desc.add_options()(k.name.c_str(), po::value<std::string>(), k.meaning.c_str());
  return desc;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

Config::Config() {
  for (const ConfigKey& k : config_keys())
    if (!k.default_value.empty()) values_[k.name] = k.default_value;
}

Config Config::from_sources(const std::optional<std::string>& config_file,
                            const std::map<std::string, std::string>& overrides) {
  Config config;
  if (config_file) {
    std::ifstream in(*config_file);
    if (!in) throw InputError("--config", *config_file, "cannot open the file");
    const po::options_description desc = key_description();
    po::parsed_options parsed(&desc);
    try {
      parsed = po::parse_config_file(in, desc, /*allow_unregistered=*/false);
    } catch (const po::unknown_option& e) {
      throw InputError(e.get_option_name(), *config_file,
                       "unknown key in the config file (see vbi --help for the keys)");
    } catch (const po::error& e) {
      throw InputError("--config", *config_file, e.what());
    }
    std::map<std::string, bool> seen;
    for (const po::option& o : parsed.options) {
      if (seen[o.string_key])
        throw InputError(o.string_key, *config_file, "key given twice in the config file");
      seen[o.string_key] = true;
      config.set(o.string_key, o.value.empty() ? std::string() : o.value.front());
    }
  }
  for (const auto& [key, value] : overrides) config.set(key, value);
  return config;
}

void Config::set(const std::string& key, const std::string& value) {
  if (find_key(key) == nullptr)
    throw InputError(key, value, "unknown key (see vbi --help for the keys)");
  const std::string v = trim(value);
  if (v.empty())
    values_.erase(key);
  else
    values_[key] = v;
  explicit_[key] = true;
}

bool Config::has(const std::string& key) const { return values_.count(key) > 0; }

bool Config::is_explicit(const std::string& key) const {
  const auto it = explicit_.find(key);
  return it != explicit_.end() && it->second;
}

const std::string& Config::text(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw InputError(key, "", "a value is required");
  return it->second;
}

double parse_number(const std::string& key, const std::string& text) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(value))
    throw InputError(key, text, "must be a finite number");
  return value;
}

long parse_integer(const std::string& key, const std::string& text) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE)
    throw InputError(key, text, "must be an integer");
  return value;
}

double Config::number(const std::string& key) const { return parse_number(key, text(key)); }

long Config::integer(const std::string& key) const { return parse_integer(key, text(key)); }

std::vector<std::string> Config::text_list(const std::string& key) const {
  std::vector<std::string> items;
  if (!has(key)) return items;
  std::stringstream stream(text(key));
  std::string item;
  while (std::getline(stream, item, ',')) {
    item = trim(item);
    if (item.empty()) throw InputError(key, text(key), "empty item in the comma list");
    items.push_back(item);
  }
  return items;
}

std::vector<double> Config::number_list(const std::string& key) const {
  std::vector<double> numbers;
  for (const std::string& item : text_list(key)) {
    try {
      numbers.push_back(parse_number(key, item));
    } catch (const InputError&) {
      throw InputError(key, text(key), "must be a comma list of finite numbers");
    }
  }
  return numbers;
}

std::vector<std::pair<std::string, std::string>> Config::resolved() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ConfigKey& k : config_keys()) {
    const auto it = values_.find(k.name);
    if (it != values_.end()) out.emplace_back(k.name, it->second);
  }
  return out;
}

}  // namespace vbi
