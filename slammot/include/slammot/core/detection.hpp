#pragma once
// One detector output box in the sensor frame.

#include "slammot/core/box3.hpp"
#include "slammot/core/object_class.hpp"

namespace slammot {

struct Detection {
  Box3 box_sensor;                         ///< In the LiDAR frame of the scan it came from.
  ObjectClass cls = ObjectClass::kCar;
  /// Calibrated c_det in [0, 1] (docs/frames-and-conventions.md, "Detector scores and c_det").
  double confidence = 0.0;
  double raw_score = 0.0;                  ///< The detector's own score (logit, [0,1], ...).
};

}  // namespace slammot
