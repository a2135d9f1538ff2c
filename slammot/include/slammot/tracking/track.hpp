#pragma once
// A track of the factor-graph tracker: its per-frame object states over the fixed-lag window and
// its bookkeeping (confidence, hits, misses).

#include <deque>

#include <Eigen/Core>

#include "slammot/core/box3.hpp"
#include "slammot/core/object_class.hpp"
#include "slammot/tracking/object_state.hpp"

namespace slammot {

/// Object state at one frame: the parameter blocks O_k, V_k and the detection it was tied to.
struct ObjectNode {
  int frame_index = 0;
  double stamp_s = 0.0;
  ObjectPoseBlock pose{0.0, 0.0, 0.0, 0.0};
  ObjectVelocityBlock velocity{0.0, 0.0};
  int detection_index = -1;  ///< Associated detection of that frame; -1 when only predicted.
};

struct Track {
  int id = -1;
  ObjectClass cls = ObjectClass::kCar;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< length, width, height (smoothed).
  double c_pre = 1.0;  ///< Prediction confidence after the last committed frame (Eq. 7).
  double c_hat = 1.0;  ///< Eq. 1 value carried into the current frame.
  double last_det_confidence = 0.0;
  double last_det_raw_score = 0.0;   ///< Detector's own score of the last associated detection.
  double last_update_stamp_s = 0.0;  ///< Stamp of the last frame with an associated detection.
  ObjectPoseBlock last_update_pose{0.0, 0.0, 0.0, 0.0};  ///< Its detection's pose, world frame.
  double last_update_speed_mps = 0.0;                    ///< The track's speed then.
  /// Covariance of (x, y, z, yaw), world frame, after the last update (prediction_gate.hpp).
  Eigen::Matrix4d P_post_world = Eigen::Matrix4d::Identity();
  int hits = 0;                 ///< Frames with an associated detection.
  double confidence_sum = 0.0;  ///< Sum of c_det over those frames.
  double raw_score_sum = 0.0;   ///< Sum of the detector's raw scores over those frames.
  int misses = 0;               ///< Consecutive frames without one.
  int age_frames = 0;
  bool confirmed = false;
  bool velocity_initialised = false;  ///< Second hit seen (two-point initialisation).
  std::deque<ObjectNode> nodes;       ///< Oldest first; back() is the current frame.

  const ObjectNode& current() const { return nodes.back(); }
  ObjectNode& current() { return nodes.back(); }
  CtrvState state() const { return {current().pose, current().velocity}; }
  Box3 boxWorld() const;
  Box3 boxAt(const ObjectNode& node) const;  ///< The track's box at one of its window's nodes.
};

}  // namespace slammot
