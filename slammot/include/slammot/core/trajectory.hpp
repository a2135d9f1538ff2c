#pragma once
// Stamped poses and track outputs: what the core returns.

#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/box3.hpp"
#include "slammot/core/object_class.hpp"

namespace slammot {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();
};
using Trajectory = std::vector<StampedPose>;

/// One track as output for one frame.
struct TrackOutput {
  int id = -1;
  ObjectClass cls = ObjectClass::kCar;
  Box3 box_world;  ///< In the core's world (odometry) frame.
  double speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double confidence = 0.0;  ///< Prediction confidence c_pre (Eq. 1, 7).
  double score = 0.0;       ///< Score written to KITTI results (varies per track).
  bool updated = false;     ///< Matched a detection this frame (false: predicted only).
  int age_frames = 0;
  int misses = 0;                ///< Consecutive frames without a match.
  int hits = 0;                  ///< Frames with a match over the track's life.
  double mean_confidence = 0.0;  ///< Mean c_det over the hits.
};

/// A track's box at an earlier frame as its fixed-lag window estimates it now (smoothed by the
/// frames since): what a lagged output writes for that frame (fixed_lag_output.hpp).
struct TrackRevision {
  int id = -1;
  int frames_ago = 0;  ///< 1 = the frame before the current one.
  Box3 box_world;
};

}  // namespace slammot
