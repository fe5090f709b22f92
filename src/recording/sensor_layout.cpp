#include "vbi/recording/sensor_layout.hpp"

namespace vbi {

namespace {
/// Column suffix and unit of each SensorQuantity, in the enum's order (all_sensor_quantities).
struct QuantityName {
  const char* suffix;
  const char* unit;
};
constexpr QuantityName quantity_names[] = {
    {"disp", "m"},   {"vel", "m/s"},  {"acc", "m/s^2"},  {"rot", "rad"},
    {"curv", "1/m"}, {"strain", "1"}, {"moment", "N m"}, {"shear", "N"},
};
static_assert(sizeof(quantity_names) / sizeof(quantity_names[0]) ==
                  sizeof(all_sensor_quantities) / sizeof(all_sensor_quantities[0]),
              "one name per sensor quantity");
}  // namespace

const char* suffix(SensorQuantity q) { return quantity_names[static_cast<int>(q)].suffix; }

const char* unit(SensorQuantity q) { return quantity_names[static_cast<int>(q)].unit; }

bool has_static_part(SensorQuantity q) {
  return q != SensorQuantity::vel && q != SensorQuantity::acc;
}

}  // namespace vbi
