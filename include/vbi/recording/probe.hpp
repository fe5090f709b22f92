#pragma once
/// \file
/// Output probes: what a crossing records every step. One list per crossing gives both the
/// history.csv column names and the row values (its recorder evaluates each probe by its
/// quantity: recording/crossing_recorder.hpp), so a column can never be out of step with its
/// value; each probe also carries its unit and the window over which it is analysed as a signal
/// (docs/theory.md, conventions).

#include <string>
#include <vector>

#include "vbi/linalg/sparse.hpp"
#include "vbi/recording/sensor_layout.hpp"
#include "vbi/structure/beam_functional.hpp"
#include "vbi/structure/beam_location.hpp"
#include "vbi/structure/beam_structure.hpp"
#include "vbi/time/integrator.hpp"

namespace vbi {

/// The time window over which a signal is analysed.
struct SignalWindow {
  enum class Kind {
    crossing,        ///< from the front axle entering the bridge to the last axle leaving it
    axle_on_bridge,  ///< while axle `axle` is on the bridge, 0 <= x_axle(t) <= L
  };
  Kind kind = Kind::crossing;
  int axle = 0;  ///< 0-based global wheel index (axle_on_bridge; vehicle 1's axles first)
};

enum class ProbeQuantity {
  time,                 ///< t [s]
  front_position,       ///< x of the front axle (or the force) [m]: vehicle 1's, or, with
                        ///< `axle` > 0, that of the vehicle whose front wheel is `axle`
  bridge_displacement,  ///< w at `location`, upward positive [m]
  bridge_acceleration,  ///< ẅ at `location` [m/s²]
  dof_displacement,     ///< state.u[dof] [m or rad]
  dof_velocity,         ///< state.v[dof] [m/s or rad/s]
  dof_acceleration,     ///< state.a[dof] [m/s² or rad/s²]
  vehicle_coordinate,   ///< combination · (u, v or a by `rate`) over the vehicle's DOFs
  contact_force,        ///< tyre contact force of `axle`, compression positive [N]
  road_elevation,       ///< road under `axle` [m]
  bridge_section,       ///< `section` applied to u, v or a (`rate` 0, 1, 2): a deck sensor
  section_force,        ///< `section`·u plus the part of the loads in the element: moment, shear,
                        ///< curvature or strain of a deck sensor (DeckResponse)
  static_section,       ///< the same in the static deck state under the current loads
  wheel_deflection,     ///< deck deflection under `axle` [m] (0 off the deck)
  wheel_moment,         ///< bending moment under `axle` [N m] (0 off the deck)
  wheel_static_deflection,  ///< the same in the static deck state
  wheel_static_moment,
};

/// The probe lists (src/recording) give the leading members in braces; the members they leave out
/// have default member initializers, so that leaving them out is stated, not an oversight.
struct Probe {
  std::string name;  ///< the history.csv column
  std::string unit;  ///< of the value, e.g. "m/s^2"
  SignalWindow window;
  ProbeQuantity quantity = ProbeQuantity::time;
  Index dof = -1;            ///< dof_*: index in the vehicle's DOFs (a coupled system) or the state
  int axle = -1;             ///< contact_force, road_elevation: 0-based global wheel index
  BeamLocation location{};   ///< bridge_*: where on the beam
  BeamFunctional section{};  ///< bridge_section, section_force, static_section: what, where
  int rate = 0;  ///< bridge_section, vehicle_coordinate: 0 displacement, 1 velocity, 2 acceleration
  Vector combination{};  ///< vehicle_coordinate: its row over the vehicle's DOFs (from `dof` on)
  /// section_force, static_section: where the point lies, and the factor on the clamped-element
  /// moment (or shear, if `shear_like`) of a load in its element (0: no load part; 1 for a
  /// moment, 1/EJ for a curvature, c/EJ for a strain). beam_functional.hpp.
  SectionPoint point{};
  double load_part_scale = 0.0;
  bool shear_like = false;
  int vehicle = 0;  ///< the 0-based vehicle (or force) a vehicle column is of (bridge columns: 0)
};

/// The probes every crossing has: t, x_front, then the bridge's fixed sensors (the middle and the
/// quarter point of the first span). Adding a bridge column is one line there
/// (src/recording/probe.cpp).
std::vector<Probe> bridge_probes(const BeamStructure& beam);

/// The probes of `layout` (appended after the vehicle's, if any): `<sensor>_<quantity>` for every
/// sensor and quantity, `<sensor>_<quantity>_static` for the quasi-static quantities when the
/// static response is asked for, then `deck_under<i>_disp`, `deck_under<i>_moment` (and their
/// `_static`) for each of `n_loads` wheels (1 = front). Throws SpecError(output_sensors) for a
/// sensor off the deck.
std::vector<Probe> sensor_probes(const BeamStructure& beam, const SensorLayout& layout,
                                 int n_loads);

/// `probes` restricted to layout.recorded (and `t`), in their order; all of them when it is
/// empty. Throws PreconditionError for a recorded name that is not among them.
std::vector<Probe> keep_recorded(std::vector<Probe> probes, const SensorLayout& layout);

/// Whether any probe needs the static deck state (DeckResponse::update before a row).
bool needs_static_state(const std::vector<Probe>& probes);

/// Fills one history row: the quantities every system shares are read from the state (DOFs from
/// `dof_offset` on: the vehicle's first DOF in a coupled system); front_position, contact_force,
/// road_elevation and the deck response are asked of the recorder through `specific(probe)`.
/// Allocates nothing.
template <class Specific>
void evaluate_probes(const std::vector<Probe>& probes, const State& state, Index dof_offset,
                     double* row, Specific&& specific) {
  for (const Probe& p : probes) {
    switch (p.quantity) {
      case ProbeQuantity::time:
        *row++ = state.t;
        break;
      case ProbeQuantity::bridge_displacement:
        *row++ = p.location.interpolate(state.u);
        break;
      case ProbeQuantity::bridge_acceleration:
        *row++ = p.location.interpolate(state.a);
        break;
      case ProbeQuantity::dof_displacement:
        *row++ = state.u[dof_offset + p.dof];
        break;
      case ProbeQuantity::dof_velocity:
        *row++ = state.v[dof_offset + p.dof];
        break;
      case ProbeQuantity::dof_acceleration:
        *row++ = state.a[dof_offset + p.dof];
        break;
      case ProbeQuantity::vehicle_coordinate: {
        const Index n = p.combination.size();
        const Index first = dof_offset + p.dof;  // the vehicle's first DOF
        *row++ = p.rate == 0   ? state.u.segment(first, n).dot(p.combination)
                 : p.rate == 1 ? state.v.segment(first, n).dot(p.combination)
                               : state.a.segment(first, n).dot(p.combination);
        break;
      }
      case ProbeQuantity::bridge_section:
        *row++ = p.rate == 0   ? p.section.apply(state.u)
                 : p.rate == 1 ? p.section.apply(state.v)
                               : p.section.apply(state.a);
        break;
      case ProbeQuantity::front_position:
      case ProbeQuantity::contact_force:
      case ProbeQuantity::road_elevation:
      case ProbeQuantity::section_force:
      case ProbeQuantity::static_section:
      case ProbeQuantity::wheel_deflection:
      case ProbeQuantity::wheel_moment:
      case ProbeQuantity::wheel_static_deflection:
      case ProbeQuantity::wheel_static_moment:
        *row++ = specific(p);
        break;
    }
  }
}

/// The names of `probes`, in order (the history columns).
std::vector<std::string> probe_names(const std::vector<Probe>& probes);

}  // namespace vbi
