#pragma once
// The Frame: what a sensor source (simulator or KITTI reader) hands the core each sweep.
// Ground truth lives in its own type (ground_truth.hpp) so the core can never peek at it.

#include <vector>

#include "slammot/core/detection.hpp"
#include "slammot/core/point_cloud.hpp"

namespace slammot {

struct Frame {
  int index = 0;         ///< Frame number within the sequence, from 0.
  double stamp_s = 0.0;  ///< Sweep start time.
  PointCloud points;     ///< Sensor frame; may be empty (tracking-only replay).
  std::vector<Detection> detections;
};

}  // namespace slammot
