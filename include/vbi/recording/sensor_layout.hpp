#pragma once
/// \file
/// What the bridge's own sensors record (`output.sensors` and the keys after it in
/// docs/interface.md): sensors at any x on the deck, each giving the quantities asked for; the
/// deck's response under every wheel; and the static response to the same loads at the same
/// positions, from which the dynamic amplification is found. docs/theory.md §2.6.

#include <optional>
#include <string>
#include <vector>

namespace vbi {

/// A sensor on the deck: its columns are `<name>_<quantity>`.
struct BridgeSensor {
  std::string name;  ///< [A-Za-z][A-Za-z0-9_]*, unique
  double x = 0.0;    ///< [m], on the deck
};

/// What a sensor measures. Signs (upward deflection w): rotation w', curvature w'' (sagging
/// positive), strain = c·w'' at the fibre c below the neutral axis (tension positive), moment
/// M = EJ w'' (sagging positive), shear V = dM/dx.
enum class SensorQuantity { disp, vel, acc, rot, curv, strain, moment, shear };

/// The column suffix and unit of a quantity ("disp", "m").
const char* suffix(SensorQuantity q);
const char* unit(SensorQuantity q);
/// Every quantity, in column order.
inline constexpr SensorQuantity all_sensor_quantities[] = {
    SensorQuantity::disp, SensorQuantity::vel,    SensorQuantity::acc,    SensorQuantity::rot,
    SensorQuantity::curv, SensorQuantity::strain, SensorQuantity::moment, SensorQuantity::shear};
/// Whether the quantity has a static counterpart (not velocity or acceleration).
bool has_static_part(SensorQuantity q);

struct SensorLayout {
  std::vector<BridgeSensor> sensors;
  /// Default: all but strain (which needs fibre_distance).
  std::vector<SensorQuantity> quantities{
      SensorQuantity::disp, SensorQuantity::vel,    SensorQuantity::acc,  SensorQuantity::rot,
      SensorQuantity::curv, SensorQuantity::moment, SensorQuantity::shear};
  double fibre_distance = 0.0;   ///< c [m] below the neutral axis (strain only)
  bool under_wheels = false;     ///< deck deflection and moment under each wheel
  bool static_response = false;  ///< `<column>_static` beside every quasi-static column
  /// Every vehicle coordinate's _disp, _vel and _acc (output.vehicle_dofs = all); otherwise the
  /// bodies' bounce disp and acc, their pitch acc and the axles' disp and acc.
  bool all_vehicle_dofs = false;
  /// Only these columns (and `t`) are recorded, in their usual order; empty: every column. A
  /// study that keeps no histories records just the columns its signals are formed from: the
  /// others (contact forces, road, deck response) cost more a step than the bridge's force
  /// product on a seed-plan crossing (benchmarks/README.md, "Columns a study records").
  std::vector<std::string> recorded;
  bool empty() const { return sensors.empty() && !under_wheels; }
};

}  // namespace vbi
