#pragma once
/// \file
/// The simplest load: a constant force crossing the bridge, without dynamics of its own.

namespace vbi {

/// A constant force P crossing at the scenario's motion (Frýba's reference case).
struct MovingForceLoad {
  double force = 1e5;  ///< P [N], downward positive
};

}  // namespace vbi
