#pragma once
// Boxes whose points the odometry leaves out (dynamic-point removal, docs/method.md): the current
// tracks predicted (CTRV) to the new scan's time and seen from the predicted ego pose, plus the
// scan's own detections. All in the sensor frame of the new scan.

#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/box3.hpp"
#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"

namespace slammot {

struct DynamicBoxOptions {
  bool from_tracks = true;
  bool from_detections = true;
  double min_detection_confidence = 0.3;  ///< Detections below are not used.
  double min_track_speed_mps = 0.0;       ///< Slower tracks are not used.
};

/// `tracks` were output at `tracks_stamp_s` in the world frame; the scan is at `stamp_s`, taken
/// from `T_world_ego_predicted`.
std::vector<Box3> dynamicBoxesSensor(const std::vector<TrackOutput>& tracks, double tracks_stamp_s,
                                     const std::vector<Detection>& detections_sensor,
                                     double stamp_s, const Eigen::Isometry3d& T_world_ego_predicted,
                                     const DynamicBoxOptions& options);

}  // namespace slammot
