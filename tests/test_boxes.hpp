#pragma once
// Box3 from centre, size and yaw in one call, for tests.

#include "slammot/core/box3.hpp"

namespace slammot::test {

inline Box3 makeBox(double x, double y, double z, double l, double w, double h, double yaw = 0.0) {
  Box3 b;
  b.center_m = {x, y, z};
  b.length_m = l;
  b.width_m = w;
  b.height_m = h;
  b.yaw_rad = yaw;
  return b;
}

}  // namespace slammot::test
