#include "vbi/recording/probe.hpp"

#include <algorithm>

#include "vbi/core/error.hpp"

namespace vbi {

std::vector<Probe> bridge_probes(const BeamStructure& beam) {
  const double first_span = beam.spec().span_lengths.front();  // [m]
  const BeamLocation midspan = beam.locate(0.5 * first_span);
  // A quarter-span sensor sees the even modes too (mode 2 has its node at midspan).
  const BeamLocation quarter = beam.locate(0.25 * first_span);
  const SignalWindow crossing{};
  return {
      {"t", "s", crossing, ProbeQuantity::time, -1, -1, {}},
      {"x_front", "m", crossing, ProbeQuantity::front_position, -1, -1, {}},
      {"bridge_mid_disp", "m", crossing, ProbeQuantity::bridge_displacement, -1, -1, midspan},
      {"bridge_mid_acc", "m/s^2", crossing, ProbeQuantity::bridge_acceleration, -1, -1, midspan},
      {"bridge_quarter_disp", "m", crossing, ProbeQuantity::bridge_displacement, -1, -1, quarter},
      {"bridge_quarter_acc", "m/s^2", crossing, ProbeQuantity::bridge_acceleration, -1, -1,
       quarter},
  };
}

namespace {

/// The functional of quantity q at x and the state rate it is applied to.
BeamFunctional sensor_functional(const BeamStructure& beam, double x, SensorQuantity q,
                                 double fibre_distance, int& rate) {
  rate = 0;
  switch (q) {
    case SensorQuantity::disp:
      return beam.section(x, SectionQuantity::deflection);
    case SensorQuantity::vel:
      rate = 1;
      return beam.section(x, SectionQuantity::deflection);
    case SensorQuantity::acc:
      rate = 2;
      return beam.section(x, SectionQuantity::deflection);
    case SensorQuantity::rot:
      return beam.section(x, SectionQuantity::rotation);
    case SensorQuantity::curv:
      return beam.section(x, SectionQuantity::curvature);
    case SensorQuantity::strain: {
      BeamFunctional f = beam.section(x, SectionQuantity::curvature);
      f.weights *= fibre_distance;
      return f;
    }
    case SensorQuantity::moment:
      return beam.section(x, SectionQuantity::moment);
    case SensorQuantity::shear:
      return beam.section(x, SectionQuantity::shear);
  }
  return {};
}

}  // namespace

std::vector<Probe> keep_recorded(std::vector<Probe> probes, const SensorLayout& layout) {
  if (layout.recorded.empty()) return probes;
  for (const std::string& name : layout.recorded)
    if (std::none_of(probes.begin(), probes.end(), [&](const Probe& p) { return p.name == name; }))
      throw PreconditionError("keep_recorded", name, "is not a column of this crossing");
  probes.erase(std::remove_if(probes.begin(), probes.end(),
                              [&](const Probe& p) {
                                return p.quantity != ProbeQuantity::time &&
                                       std::find(layout.recorded.begin(), layout.recorded.end(),
                                                 p.name) == layout.recorded.end();
                              }),
               probes.end());
  return probes;
}

std::vector<Probe> sensor_probes(const BeamStructure& beam, const SensorLayout& layout,
                                 int n_loads) {
  std::vector<Probe> probes;
  const SignalWindow crossing{};
  for (const BridgeSensor& sensor : layout.sensors) {
    if (!(sensor.x >= 0.0 && sensor.x <= beam.length()))
      throw SpecError(
          "output.sensors", sensor.name + ":" + format_number(sensor.x),
          "the sensor must lie on the deck, within [0, " + format_number(beam.length()) + "] m");
    const SectionPoint point = beam.section_point(sensor.x);
    const double ej = beam.element_bending_stiffness(point.element);
    // The load part of the section forces (beam_functional.hpp): per unit clamped-element moment.
    const auto load_scale = [&](SensorQuantity q) {
      switch (q) {
        case SensorQuantity::curv:
          return 1.0 / ej;
        case SensorQuantity::strain:
          return layout.fibre_distance / ej;
        case SensorQuantity::moment:
        case SensorQuantity::shear:
          return 1.0;
        default:
          return 0.0;
      }
    };
    const auto make = [&](SensorQuantity q, ProbeQuantity kind, const std::string& name) {
      Probe p{name, unit(q), crossing, kind, -1, -1, {}};
      p.section = sensor_functional(beam, sensor.x, q, layout.fibre_distance, p.rate);
      p.point = point;
      p.load_part_scale = load_scale(q);
      p.shear_like = q == SensorQuantity::shear;
      if (kind == ProbeQuantity::bridge_section && p.load_part_scale != 0.0)
        p.quantity = ProbeQuantity::section_force;
      return p;
    };
    for (SensorQuantity q : layout.quantities)
      probes.push_back(make(q, ProbeQuantity::bridge_section, sensor.name + "_" + suffix(q)));
    if (!layout.static_response) continue;
    for (SensorQuantity q : layout.quantities)
      if (has_static_part(q))
        probes.push_back(
            make(q, ProbeQuantity::static_section, sensor.name + "_" + suffix(q) + "_static"));
  }
  if (layout.under_wheels) {
    for (int i = 0; i < n_loads; ++i) {
      const std::string name = "deck_under" + std::to_string(i + 1);
      const SignalWindow on_bridge{SignalWindow::Kind::axle_on_bridge, i};
      probes.push_back(
          {name + "_disp", "m", on_bridge, ProbeQuantity::wheel_deflection, -1, i, {}});
      probes.push_back(
          {name + "_moment", "N m", on_bridge, ProbeQuantity::wheel_moment, -1, i, {}});
      if (!layout.static_response) continue;
      probes.push_back({name + "_disp_static",
                        "m",
                        on_bridge,
                        ProbeQuantity::wheel_static_deflection,
                        -1,
                        i,
                        {}});
      probes.push_back({name + "_moment_static",
                        "N m",
                        on_bridge,
                        ProbeQuantity::wheel_static_moment,
                        -1,
                        i,
                        {}});
    }
  }
  return probes;
}

bool needs_static_state(const std::vector<Probe>& probes) {
  for (const Probe& p : probes)
    if (p.quantity == ProbeQuantity::static_section ||
        p.quantity == ProbeQuantity::wheel_static_deflection ||
        p.quantity == ProbeQuantity::wheel_static_moment)
      return true;
  return false;
}

std::vector<std::string> probe_names(const std::vector<Probe>& probes) {
  std::vector<std::string> names;
  names.reserve(probes.size());
  for (const Probe& p : probes) names.push_back(p.name);
  return names;
}

}  // namespace vbi
