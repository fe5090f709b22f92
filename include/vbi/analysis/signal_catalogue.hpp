#pragma once
/// \file
/// The signals a crossing can analyse: every recorded probe but t, each over its window, and the
/// derived signals, which declare the recorded columns they are formed from (a sensor-noise model
/// puts its noise on those sources). docs/theory.md, conventions:
///   `axle<i>_*`, `contact<i>_force`, `road<i>`: while axle i is on the bridge, 0 <= x_i(t) <= L;
///   axle_difference: D(t) = a_rear(t + s/v) − a_front(t) while the FRONT axle is on the bridge
///     (the rear is then where the front was; s = front-to-rear distance);
///   `contact<i>_disp`, `contact<i>_acc`: the contact-point response of wheel i (Yang et al.): the
///     elevation u_c of the point where the tyre touches the deck (bridge deflection + road) and
///     its acceleration, recovered from the axle's response and its tyre force (theory §6.2):
///       k_t e + c_t ė = F − W,   e = u_c − y_axle,   u_c = y_axle + e,   ü_c = ÿ_axle + ë,
///     while axle i is on the bridge;
///   everything else (bridge_*, body_*, x_front): from the front axle entering to the rear leaving
///     (with traffic: from the first wheel of any vehicle entering to the last one leaving);
///   a further vehicle's `v<k>_axle<i>_*`, ...: while that wheel is on the bridge.

#include <string>
#include <utility>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/scenario.hpp"
#include "vbi/recording/probe.hpp"
#include "vbi/vehicle/vehicle.hpp"

namespace vbi {

/// Where the axles are: x_i(t) = start + v t − distance_behind_front[i].
struct CrossingGeometry {
  double speed = 20.0;                             ///< v0 [m/s]
  double start = 0.0;                              ///< front axle at t = 0 [m]
  double acceleration = 0.0;                       ///< a [m/s^2] (vehicle_motion.hpp)
  std::shared_ptr<const SpeedProfile> profile = nullptr;     ///< v(x), or none (vehicle_motion.hpp)
  double bridge_length = 15.0;                     ///< [m]
  std::vector<double> distance_behind_front{0.0};  ///< [m], one per axle (moving force: {0})
  /// Further vehicles (traffic): their motions, and for each of their wheels in global order
  /// (wheel distance_behind_front.size() + j) its vehicle (index into traffic_motions) and its
  /// distance behind that vehicle's front axle [m].
  std::vector<VehicleMotion> traffic_motions;
  std::vector<int> traffic_wheel_vehicle;
  std::vector<double> traffic_wheel_behind;
};
CrossingGeometry crossing_geometry(const Scenario& scenario);

struct SignalDefinition {
  std::string name;  ///< e.g. axle1_acc, axle_difference
  std::string unit;  ///< e.g. m/s^2
  SignalWindow window;
  /// The recorded columns it is formed from: {name} for a probe, {axle1_acc, axle<n>_acc} for
  /// the axle difference.
  std::vector<std::string> sources;
  enum class Kind {
    probe,                 ///< the recorded column itself
    axle_difference,       ///< D(t) = a_rear(t + s/v) − a_front(t) of its two sources
    contact_displacement,  ///< u_c from sources {`axle<i>_disp`, `contact<i>_force`}
    contact_acceleration,  ///< ü_c from sources {`axle<i>_acc`, `contact<i>_force`}
  };
  Kind kind = Kind::probe;
  /// Contact-point signals: the wheel's tyre and its static load.
  double tyre_stiffness = 0.0;  ///< k_t [N/m]
  double tyre_damping = 0.0;    ///< c_t [N s/m]
  double static_load = 0.0;     ///< W [N]
};

class SignalCatalogue {
 public:
  /// Every probe but t; with two or more axles also axle_difference (front and last axle); with
  /// `vehicle` given, the contact-point response of each wheel (`contact<i>_disp`,
  /// `contact<i>_acc`).
  explicit SignalCatalogue(const std::vector<Probe>& probes, const VehicleSpec* vehicle = nullptr);
  const std::vector<SignalDefinition>& signals() const { return signals_; }
  /// The signal called `name`, or nullptr.
  const SignalDefinition* find(const std::string& name) const;

 private:
  std::vector<SignalDefinition> signals_;
};

/// The time window [s] of `window` for this geometry.
std::pair<double, double> window_times(const CrossingGeometry& geometry,
                                       const SignalWindow& window);

/// The signal cut to its window. The history has a uniform step dt from its first row (usually
/// t = 0, later when an ensemble keeps only the rows it analyses). Throws PreconditionError if
/// the window has fewer than 2 samples or a source column is missing.
std::vector<double> extract_signal(const HistoryTable& history, const CrossingGeometry& geometry,
                                   const SignalDefinition& signal, double dt);

}  // namespace vbi
