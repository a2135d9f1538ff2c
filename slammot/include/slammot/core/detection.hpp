#pragma once
// One detector output box in the sensor frame (c_det: docs/frames-and-conventions.md).

#include "slammot/core/box3.hpp"
#include "slammot/core/object_class.hpp"

namespace slammot {

struct Detection {
  Box3 box_sensor;  ///< In the LiDAR frame of the scan it came from.
  ObjectClass cls = ObjectClass::kCar;
  double confidence = 0.0;  ///< Calibrated c_det in [0, 1].
  double raw_score = 0.0;   ///< The detector's own score (logit, [0,1], ...).
};

}  // namespace slammot
