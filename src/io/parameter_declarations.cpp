// Every key of vbi, declared once: its spelling (where else a key is spelt, in an error or a
// check, tests/io/key_literals_test.cpp checks that it is declared),
// unit, range, help and the field it is bound to — the vehicle, traffic, road, solver, output,
// ensemble and study keys here, the bridge's in bridge_parameter_declarations.cpp. The reading of
// a configuration into these fields and their conversion into the library's typed specs are in
// parameters.cpp.
#include "parameter_declarations.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <memory>

#include "vbi/io/parameters.hpp"
#include "vbi/io/road_file.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/structure/modal_analysis.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/vehicle/multibody_file.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

namespace {

const std::vector<std::string> road_classes{"A", "B", "C", "D", "E", "F", "G", "H"};

std::vector<std::string> vehicle_models() {
  std::vector<std::string> names{"moving_force"};
  for (const VehiclePreset& p : vehicle_presets()) names.push_back(p.name);
  names.push_back("file");
  return names;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const VehiclePreset& p : vehicle_presets()) names.push_back(p.name);
  return names;
}

std::vector<std::string> indicator_names() {
  std::vector<std::string> names;
  for (Indicator i : all_indicators) names.push_back(to_string(i));
  return names;
}

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const IntegratorEntry& e : integrator_registry()) names.push_back(e.name);
  return names;
}

std::shared_ptr<const SpeedProfile> read_speed_profile(const std::string& path) {
  if (trim(path).empty() || trim(path) == "none") return nullptr;
  try {
    XyData data = read_xy_file(path, "x_m", "speed_m_s");
    return std::make_shared<const SpeedProfile>(data.x, data.y, path);
  } catch (const RoadFileError& e) {
    throw InputError("vehicle.speed_profile", path, e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError("vehicle.speed_profile", path, e.what());
  }
}

}  // namespace

void declare_vehicle(ParameterList& l, RunParameters& p) {
  std::string models = "moving_force (a constant force, no dynamics)";
  for (const VehiclePreset& v : vehicle_presets()) models += "; " + v.name + ": " + v.description;
  models += "; file: the multibody vehicle of vehicle.file";
  l.add_choice("vehicle.model", p.vehicle_model, models, vehicle_models());
  l.add_file("vehicle.file", p.vehicle_file,
        "vehicle.model = file: an INI file of [body.NAME], [axle.NAME], [spring.NAME] and "
        "[hinge.NAME] sections (docs/interface.md, Vehicle files; data/vehicles/ has examples)");
  l.add("vehicle.speed", p.motion.speed, "m/s",
        "speed at t = 0 (constant unless vehicle.acceleration is given)", Range::positive());
  l.add("vehicle.start", p.motion.start, "m",
        "front-axle position at t = 0 (x = 0 is the left support, negative = on the approach "
        "road); a vehicle with axles on the bridge starts in the coupled static equilibrium, a "
        "moving force starts at <= 0");
  l.add("vehicle.acceleration", p.motion.acceleration, "m/s^2",
        "constant acceleration from vehicle.speed at t = 0 (negative = braking; the vehicle must "
        "leave the bridge before it stops); the convective terms use the current speed, braking "
        "forces on the deck are not modelled");
  ParameterInfo speed_profile{
      "vehicle.speed_profile", "", "",
      "none, or a CSV x_m,speed_m_s: at least 2 rows, x increasing, speeds > 0; not with "
      "vehicle.speed or vehicle.acceleration",
      "the front axle's speed v(x) over its position x (as vehicle.start), linear between "
      "the rows, the end values before the first and after the last; the speed at t = 0 is "
      "v(vehicle.start)"};
  speed_profile.is_file_path = true;
  l.declare(
      std::move(speed_profile),
      [&p](const std::string& text) { p.motion.profile = read_speed_profile(text); },
      [&p] { return p.motion.profile ? p.motion.profile->source() : std::string(); });
  l.add("vehicle.force", p.force.force, "N", "moving_force only: the force, downward");
  declare_vehicle_changes(l, p.vehicle_changes, "vehicle.", "");
}

void declare_vehicle_changes(ParameterList& l, VehicleChanges& c, const std::string& prefix,
                             const std::string& of_vehicle) {
  // of_vehicle: "" for vehicle 1, "vehicle N: " in front of a further vehicle's help.
  const std::string& lead = of_vehicle;
  const std::string preset = "preset";
  const auto k = [&](const char* name) { return prefix + name; };
  l.add(k("body_mass"), c.body_mass, "kg", lead + "sprung mass", Range::positive(), preset);
  l.add(k("body_pitch_inertia"), c.body_pitch_inertia, "kg m^2",
        lead + "pitch inertia of a pitching body", Range::positive(), preset);
  l.add(k("axle_spacing"), c.axle_spacing, "m",
        lead + "half_car: front-to-rear axle distance, centre of mass midway unless " + prefix +
            "axle_offsets is given",
        Range::positive(), preset);
  l.add(k("axle_offsets"), c.axle_offsets, "m",
        lead + "signed distance of each axle ahead of the body's centre of mass, front first " +
            "(overrides " + prefix + "axle_spacing; not used by quarter_car)");
  l.add(k("axle_mass"), c.axle_mass, "kg",
        lead + "unsprung mass per axle, one value or a list front to rear",
        Range::positive());
  l.add(k("suspension_stiffness"), c.suspension_stiffness, "N/m",
        lead + "one value or a list", Range::positive());
  l.add(k("suspension_damping"), c.suspension_damping, "N s/m", lead + "one value or a list",
        Range::non_negative());
  l.add(k("tyre_stiffness"), c.tyre_stiffness, "N/m", lead + "one value or a list",
        Range::positive());
  l.add(k("tyre_damping"), c.tyre_damping, "N s/m", lead + "one value or a list",
        Range::non_negative());
  l.add(k("gravity"), c.gravity, "m/s^2",
        lead + "acceleration of gravity (static axle loads)" +
            (lead.empty() ? "; also the further vehicles' unless their own is given"
                          : " (default vehicle.gravity, else the preset's)"),
        Range::positive(), preset);
}

void declare_further_vehicle(ParameterList& l, FurtherVehicleKeys& v, const std::string& number) {
  const std::string prefix = "vehicle." + number + ".";
  const std::string lead = "vehicle " + number + ": ";
  const auto k = [&](const char* name) { return prefix + name; };
  l.add_choice(k("model"), v.model,
               lead + "a further vehicle, section [vehicle." + number +
                   "] (numbered 2, 3, ... in order; instead of the traffic.* lists): a "
                   "vehicle.model choice (default vehicle.model; the same model is vehicle 1's "
                   "vehicle with its vehicle.* changes, another its preset with its own)",
               vehicle_models());
  l.add_file(k("file"), v.file, lead + "model = file: its vehicle file (default vehicle.file)");
  l.add(k("force"), v.force, "N", lead + "moving_force: its force, downward", Range{},
        "vehicle.force");
  l.add(k("speed"), v.speed, "m/s", lead + "speed at its start", Range::positive(),
        "vehicle.speed");
  l.add(k("start"), v.start, "m",
        lead + "front-axle position at t = 0 (default: its place in a convoy of the vehicles "
               "without a start, at traffic.headway)",
        Range{}, "convoy");
  l.add(k("start_time"), v.start_time, "s",
        lead + "time it starts from its start position, standing there until then",
        Range::non_negative(), "0");
  l.add(k("acceleration"), v.acceleration, "m/s^2",
        lead + "constant acceleration from its start (negative = braking)", Range{}, "0");
  l.add_choice(k("direction"), v.direction,
               lead + "forward (left to right, the default) or backward (right to left: its "
                      "front axle leads towards x = 0)",
               {"forward", "backward"});
  declare_vehicle_changes(l, v.changes, prefix, lead);
}

void declare_traffic(ParameterList& l, RunParameters& p) {
  const std::string per_vehicle =
      " (one value for every further vehicle, or one per vehicle; vehicle 1 is vehicle.*)";
  l.add("traffic.models", p.traffic_models,
        "further vehicles on the road at the same time, e.g. half_car,half_car: all vehicles or, "
        "with vehicle.model = moving_force, all moving_force (default vehicle.model; a model "
        "equal to vehicle.model is vehicle 1's vehicle with its vehicle.* changes, another is its "
        "preset)" +
            per_vehicle,
        vehicle_models());
  l.add("traffic.forces", p.traffic_forces, "N",
        "moving forces only: each further force, downward (default vehicle.force)" + per_vehicle);
  l.add("traffic.speeds", p.traffic_speeds, "m/s",
        "speed of each further vehicle at its start (default vehicle.speed)" + per_vehicle,
        Range::positive());
  l.add("traffic.starts", p.traffic_starts, "m",
        "front-axle position of each further vehicle at t = 0 (default: a convoy at "
        "traffic.headway; backward vehicles from L - vehicle.start on)" +
            per_vehicle);
  l.add("traffic.start_times", p.traffic_start_times, "s",
        "time each further vehicle starts from its start position, standing there until then "
        "(default 0)" +
            per_vehicle,
        Range::non_negative());
  l.add("traffic.directions", p.traffic_directions,
        "forward (left to right, as vehicle 1) or backward (right to left: its front axle "
        "leads towards x = 0)" +
            per_vehicle,
        {"forward", "backward"});
  l.add("traffic.accelerations", p.traffic_accelerations, "m/s^2",
        "constant acceleration of each further vehicle from its start (default 0; negative = "
        "braking)" +
            per_vehicle);
  l.add("traffic.headway", p.traffic_headway, "m",
        "without traffic.starts: front-axle to front-axle distance of a convoy; forward vehicle "
        "k + 1 starts k headways behind vehicle.start, the m-th backward one at "
        "L - vehicle.start + (m - 1) headways",
        Range::positive(), "");
  l.declare(
      {"traffic.count", "", "all", "integer >= 0, at most the number listed",
       "how many of the listed further vehicles are present (the first ones): 0 = vehicle 1 "
       "alone; without any list, that many copies of the defaults"},
      [&p](const std::string& text) {
        const std::string t = trim(text);
        if (t == "all") {
          p.traffic_count.reset();
          return;
        }
        long n = 0;
        try {
          n = parse_integer("traffic.count", t);
        } catch (const InputError&) {
          throw InputError("traffic.count", text, "must be all or an integer >= 0");
        }
        if (n < 0 || n > 1000)
          throw InputError("traffic.count", text,
                           "must be all or an integer 0 .. 1000 (further vehicles)");
        p.traffic_count = n;
      },
      [&p] { return p.traffic_count ? std::to_string(*p.traffic_count) : std::string("all"); },
      {[&p](double n) {
         if (n != std::floor(n) || n < 0 || n > 1000)
           throw InputError("traffic.count", format_number(n),
                            "must be all or an integer 0 .. 1000 (further vehicles)");
         p.traffic_count = static_cast<long>(n);
       },
       [&p]() -> std::optional<double> {
         if (!p.traffic_count) return std::nullopt;
         return static_cast<double>(*p.traffic_count);
       }});
}

void declare_road(ParameterList& l, RunParameters& p) {
  l.add_choice("road.profile", p.road_profile, "smooth, iso8608 or file",
               {"smooth", "iso8608", "file"});
  l.add_choice("road.class", p.road_class,
               "ISO 8608 class (geometric-mean G_d(n0) of the class unless road.psd_level is set)",
               road_classes);
  l.add("road.psd_level", p.road_psd_level, "m^3",
        "G_d(n0 = 0.1 cycles/m), overrides the class (class H: 0.262 m^3)", {0.0, 1.0, true},
        "");
  l.add("road.seed", p.iso.seed, "", "random seed of the profile (std::mt19937_64)",
        Range::non_negative());
  l.add("road.n_min", p.iso.n_min, "cycles/m", "lowest spatial frequency of the ISO profile",
        Range::positive());
  l.add("road.n_max", p.iso.n_max, "cycles/m", "highest spatial frequency of the ISO profile",
        Range::positive());
  l.add("road.dx", p.iso.dx, "m", "sample spacing of the generated or resampled profile",
        Range::positive());
  l.add_file("road.file", p.road_file,
        "CSV with header x_m,elevation_m, x in bridge coordinates, linear interpolation");
  l.add("road.footprint", p.road_footprint, "m", "tyre-patch moving-average length (0.24 is usual)",
        {0.0, 10.0});
}

void declare_solver(ParameterList& l, RunParameters& p) {
  std::string help;
  for (const IntegratorEntry& e : integrator_registry())
    help += (help.empty() ? "" : "; ") + e.name + ": " + e.description;
  l.add_choice("solver.integrator", p.integrator, help, integrator_names());
  l.add("solver.dt", p.dt, "s", "time step (for ida: output interval)", Range::positive());
  l.add("solver.theta", p.wilson.theta, "",
        "Wilson theta (>= (1+sqrt(3))/2 for unconditional stability; 1.420815 is optimal)",
        Range{WilsonTheta::stability_limit(), WilsonTheta::largest_theta()});
  l.add("solver.newmark_beta", p.newmark.beta, "", "Newmark beta", {0.0, 1.0});
  l.add("solver.newmark_gamma", p.newmark.gamma, "", "Newmark gamma (gamma < 1/2 is unstable)",
        {0.5, 1.0});
  l.add("solver.rtol", p.ida.rtol, "", "IDA relative tolerance", Range::positive());
  l.add("solver.atol", p.ida.atol, "m, m/s", "IDA absolute tolerance", Range::positive());
  l.add("solver.max_order", p.ida.max_order, "", "IDA maximum BDF order", {1.0, 5.0});
  l.declare(
      {"solver.end", "s", "", "exit | a time > 0",
       "exit = when the rear axle leaves the bridge, or an end time"},
      [&p](const std::string& text) {
        const std::string t = trim(text);
        if (t == "exit") {
          p.end_time.reset();
          return;
        }
        double v = 0.0;
        try {
          v = parse_number("solver.end", t);
        } catch (const InputError&) {
          throw InputError("solver.end", text, "must be 'exit' or a time > 0 [s]");
        }
        if (!(v > 0.0)) throw InputError("solver.end", text, "must be 'exit' or a time > 0 [s]");
        p.end_time = v;
      },
      [&p] { return p.end_time ? format_number(*p.end_time) : std::string("exit"); },
      {[&p](double t) {
         if (!(t > 0.0))
           throw InputError("solver.end", format_number(t), "must be 'exit' or a time > 0 [s]");
         p.end_time = t;
       },
       [&p] { return p.end_time; }});
}

void declare_output(ParameterList& l, RunParameters& p) {
  l.add("output.psd", p.output_psd,
        "signals whose PSD vbi run writes to psd.csv: history columns (e.g. axle1_acc, "
        "bridge_mid_acc) or axle_difference");
  l.declare(
      {"output.sensors", "m", "",
       "x or name:x,... with 0 <= x <= L; a name is a letter then letters, digits or _",
       "deck sensors anywhere: columns <name>_<quantity> (default names sensor1, sensor2, ...)"},
      [&p](const std::string& text) {
        std::vector<BridgeSensor> sensors;
        const std::string items = trim(text) == "none" ? std::string() : text;
        for (const std::string& item : split_list("output.sensors", items)) {
          const std::size_t colon = item.rfind(':');
          BridgeSensor sensor;
          sensor.name = colon == std::string::npos ? "sensor" + std::to_string(sensors.size() + 1)
                                                   : trim(item.substr(0, colon));
          const std::optional<double> x =
              as_number(trim(colon == std::string::npos ? item : item.substr(colon + 1)));
          if (!x)
            throw InputError("output.sensors", item,
                             "each sensor is x or name:x with x a number [m]");
          sensor.x = *x;
          const bool name_ok = !sensor.name.empty() &&
                               std::isalpha(static_cast<unsigned char>(sensor.name[0])) &&
                               std::all_of(sensor.name.begin(), sensor.name.end(), [](char c) {
                                 return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                               });
          if (!name_ok)
            throw InputError("output.sensors", item,
                             "a sensor name is a letter followed by letters, digits or _");
          for (const char* reserved :
               {"bridge_", "body", "axle", "contact", "road", "deck_under", "x_front"})
            if (sensor.name.rfind(reserved, 0) == 0)
              throw InputError("output.sensors", item,
                               std::string("a sensor name must not start with '") + reserved +
                                   "' (the name of other history columns)");
          for (const BridgeSensor& s : sensors)
            if (s.name == sensor.name)
              throw InputError("output.sensors", item,
                               "two sensors are named '" + sensor.name + "'");
          sensors.push_back(sensor);
        }
        p.sensors.sensors = std::move(sensors);
      },
      [&p] {
        std::string out;
        for (const BridgeSensor& s : p.sensors.sensors)
          out += (out.empty() ? "" : ",") + s.name + ":" + format_number(s.x);
        return out;
      });
  {
    std::vector<std::string> names;
    for (SensorQuantity q : all_sensor_quantities) names.push_back(suffix(q));
    l.add("output.sensor_quantities", p.sensor_quantities,
          "what each sensor records: disp, vel, acc, rot, curv, strain (needs "
          "output.fibre_distance), moment, shear",
          names);
  }
  l.add("output.fibre_distance", p.sensors.fibre_distance, "m",
        "distance of the strain fibre below the neutral axis (bottom fibre: positive; strain = "
        "distance x curvature, tension positive)");
  l.add("output.under_wheels", p.sensors.under_wheels,
        "true: also record the deck deflection and bending moment under each wheel "
        "(deck_under<i>_disp, deck_under<i>_moment)");
  l.add_choice("output.vehicle_dofs", p.vehicle_dofs,
               "standard: each body's bounce _disp and _acc, its pitch _acc, each axle's _disp and "
               "_acc; all: _disp, _vel and _acc of every body bounce and pitch and every axle",
               {"standard", "all"});
  l.add("output.static_response", p.sensors.static_response,
        "true: beside every sensor and under-wheel column of a quasi-static quantity, its static "
        "response to the same loads at the same positions (<column>_static); extremes.csv gives "
        "the dynamic amplification");
  l.declare(
      {"psd.window", "", "", "hann | rectangular", "data window of the periodograms"},
      [&p](const std::string& text) {
        const std::string t = trim(text);
        if (t == "hann")
          p.psd.window = Window::hann;
        else if (t == "rectangular")
          p.psd.window = Window::rectangular;
        else
          throw InputError("psd.window", text, "must be hann or rectangular");
      },
      [&p] { return std::string(p.psd.window == Window::hann ? "hann" : "rectangular"); });
  // At most 2^24 points: the DFT's complex buffer is then 256 MiB (16 B a point; a thread each in
  // a study), and a record of 2^24 samples is 4.7 h at 1 kHz, past any crossing. Above, it was
  // allocated until bad_alloc.
  l.add("psd.n_fft", p.psd.n_fft, "",
        "zero-padded DFT length (a common frequency grid for every signal)",
        {2.0, 16777216.0});
  l.add("psd.max_frequency", p.psd.max_frequency_hz, "Hz", "psd.csv rows up to this frequency",
        Range::positive());
  l.add("psd.band_half_width", p.psd.band_half_width_hz, "Hz",
        "band power = PSD integrated over f1 +- this", Range::positive());
}

void declare_ensemble(ParameterList& l, RunParameters& p) {
  l.add("ensemble.damping_ratios", p.ensemble_damping_ratios, "",
        "bridge damping levels, ascending; the first is the reference", {0.0, 1.0, false, true}, 2);
  l.add("ensemble.profiles", p.ensemble_profiles, "",
        "road realisations per damping level (seeds road.seed + i)", Range::at_least(1));
  l.add("ensemble.speeds", p.ensemble_speeds, "m/s", "nominal speeds (default: vehicle.speed)",
        Range::positive());
  l.add("ensemble.vehicles", p.ensemble_vehicles,
        "vehicle presets, e.g. quarter_car,half_car (default: vehicle.model)", preset_names());
  l.add("ensemble.road_classes", p.ensemble_road_classes,
        "ISO 8608 classes, e.g. A,B (default: road.class; needs road.profile = iso8608)",
        road_classes);
  l.add("ensemble.signals", p.ensemble_signals,
        "signals analysed (default: axle1_acc, and axle_difference for vehicles with two or more "
        "axles)");
  l.add("ensemble.noise", p.ensemble_noise, "signal unit",
        "RMS of white sensor noise added to each measured signal (m/s^2 for accelerations)",
        Range::non_negative());
  l.add("ensemble.speed_scatter", p.ensemble_speed_scatter, "m/s",
        "RMS scatter of the speed about its nominal value, drawn per sample",
        Range::non_negative());
  l.add("ensemble.seed", p.ensemble_seed, "",
        "base seed of the noise and speed draws (per sample from (seed, index))",
        Range::non_negative());
  l.add("ensemble.keep_histories", p.ensemble_keep_histories,
        "true: also keep every sample's sensor history (histories/, ensemble.history_format)");
  l.add_choice("ensemble.history_format", p.ensemble_history_format,
               "the kept histories: hdf5 (histories/<writer>.<session>.<chunk>.h5, a dataset "
               "sample_<index> each) or csv (histories/sample_<index>.csv)",
               {"hdf5", "csv"});
  l.add("ensemble.history_compression", p.ensemble_history_compression, "",
        "deflate level of the kept HDF5 histories (after the shuffle filter; 0: none); the "
        "chunks are compressed on the study's threads",
        Range{0.0, 9.0});
  l.add("ensemble.spectra_compression", p.ensemble_spectra_compression, "",
        "deflate level of the spectra store spectra/*.h5 (after the shuffle filter; 0: none, "
        "the default: the spectra keep ~80 % of their size at 4 for 3x the time of the write, "
        "which runs between the study's chunks)",
        Range{0.0, 9.0});
}

void declare_study(ParameterList& l, RunParameters& p) {
  l.add("study.condition", p.study_condition,
        "the key whose levels the indicators must tell apart, e.g. bridge.damage (default: "
        "bridge.damping_ratio with the levels ensemble.damping_ratios)");
  l.add("study.levels", p.study_levels,
        "the condition's values separated by |, the first the reference, e.g. none | "
        "6.75:8.25:0.9");
  l.add("study.labels", p.study_labels,
        "a label per condition level, e.g. healthy,EJ-10% (default: the values)");
  l.add("study.replicates", p.study_replicates, "",
        "road realisations per cell, seeds road.seed + replicate, shared by the condition's "
        "levels (paired)",
        Range::at_least(1), "ensemble.profiles");
  l.add("study.seed", p.study_seed, "",
        "study seed: every draw and noise stream is a function of (seed, sample index, name)",
        Range::non_negative(), "ensemble.seed");
  l.add("study.signals", p.study_signals,
        "signals analysed: history columns, axle_difference, contact<i>_disp, contact<i>_acc "
        "(default: ensemble.signals)");
  l.add("study.indicators", p.study_indicators, "indicators of every signal", indicator_names());
  l.add("study.band", p.study_band,
        "band power band low:high [Hz] (default: the reference condition's f1 +- "
        "psd.band_half_width)");
  l.add("study.search_band", p.study_search_band,
        "peak_frequency search band low:high [Hz] (default: the reference f1 x [0.5, 1.5])");
  l.add("study.sampling_rate", p.study_sampling_rate, "Hz",
        "the sensors' sampling rate (0 = the solver's 1/solver.dt; else resampled)",
        Range::non_negative());
  l.add("study.anti_alias", p.study_anti_alias, "Hz",
        "cutoff of the sensors' anti-alias low-pass, order-4 Butterworth, zero phase (0 = none)",
        Range::non_negative());
  l.add("study.crossings", p.study_crossings, "",
        "numbers of crossings averaged in the power analysis", Range::at_least(1), 1);
  l.add("study.target_auc", p.study_target_auc, "", "AUC at which a change counts as detected",
        {0.5, 1.0, true, true});
  l.add("study.false_alarm_rate", p.study_false_alarm_rate, "",
        "false-alarm rate of the detection threshold", {0.0, 1.0, true, true});
  l.add("study.false_detection", p.study_false_detection, "",
        "error rate of a stated number of crossings (the intervals are at 1 - it): in a study "
        "of no change, the fraction of cells that may state one",
        {0.0, 0.5, true, false});
}

bool is_open_study_key(const std::string& k) {
  // The open study sections: `<prefix><key or signal>`, the key or signal of the user's choosing.
  for (const char* prefix :
       {"study.axis.", "study.draw.", "study.scatter.", "study.noise.", "study.noise_density."}) {
    const std::string pre(prefix);
    if (k.size() > pre.size() && k.compare(0, pre.size(), pre) == 0) return true;
  }
  return false;
}

void declare_parameters(ParameterList& list, RunParameters& p) {
  declare_bridge(list, p);
  declare_vehicle(list, p);
  declare_traffic(list, p);
  for (std::size_t j = 0; j < p.further_vehicles.size(); ++j)
    declare_further_vehicle(list, p.further_vehicles[j], std::to_string(j + 2));
  declare_road(list, p);
  declare_solver(list, p);
  declare_output(list, p);
  declare_ensemble(list, p);
  declare_study(list, p);
}

const std::vector<ParameterInfo>& parameter_infos() {
  static const std::vector<ParameterInfo> infos = [] {
    RunParameters defaults;
    ParameterList list;
    declare_parameters(list, defaults);
    // The keys of every further vehicle, once, as vehicle.<n>.* (numbered_vehicle_key).
    FurtherVehicleKeys further;
    const std::size_t first = list.infos().size();
    declare_further_vehicle(list, further, "<n>");
    std::vector<ParameterInfo> out = list.infos();
    // Declared after traffic.*, shown after the vehicle.* keys.
    std::vector<ParameterInfo> numbered(out.begin() + static_cast<long>(first), out.end());
    out.resize(first);
    auto after_vehicle = std::find_if(out.begin(), out.end(), [](const ParameterInfo& i) {
      return i.key.rfind("traffic.", 0) == 0;
    });
    out.insert(after_vehicle, numbered.begin(), numbered.end());
    return out;
  }();
  return infos;
}

std::string further_vehicle_number(const std::string& key) {
  const std::string prefix = "vehicle.";
  if (key.rfind(prefix, 0) != 0) return "";
  std::size_t end = prefix.size();
  while (end < key.size() && std::isdigit(static_cast<unsigned char>(key[end]))) ++end;
  if (end == prefix.size() || end >= key.size() || key[end] != '.') return "";
  return key.substr(prefix.size(), end - prefix.size());
}

std::string numbered_vehicle_key(const std::string& key) {
  const std::string number = further_vehicle_number(key);
  if (number.empty()) return key;
  return "vehicle.<n>" + key.substr(std::string("vehicle.").size() + number.size());
}

const ParameterInfo* parameter_info(const std::string& key) {
  const std::string declared = numbered_vehicle_key(key);
  for (const ParameterInfo& info : parameter_infos())
    if (info.key == declared) return &info;
  return nullptr;
}

std::vector<std::string> bridge_keys() {
  RunParameters defaults;
  ParameterList list;
  declare_bridge(list, defaults);
  std::vector<std::string> keys;
  for (const ParameterInfo& info : list.infos()) keys.push_back(info.key);
  return keys;
}

bool is_bridge_key(const std::string& key) {
  static const std::vector<std::string> keys = bridge_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::vector<std::string> declared_keys() {
  std::vector<std::string> keys;
  for (const ParameterInfo& info : parameter_infos()) keys.push_back(info.key);
  return keys;
}

}  // namespace vbi
