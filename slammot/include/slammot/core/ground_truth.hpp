#pragma once
// Exact ground truth of one frame, kept apart from Frame (the core never sees it).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/box3.hpp"
#include "slammot/core/object_class.hpp"

namespace slammot {

struct GroundTruthObject {
  int id = -1;       ///< Stable track id over the sequence.
  std::string name;  ///< Source name (SUMO vehicle id, KITTI "<track_id>").
  ObjectClass cls = ObjectClass::kCar;
  Box3 box_world;  ///< World frame (ENU for the simulator).
  double speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  int points_on_object = 0;       ///< LiDAR returns that hit this object in the frame's sweep.
  double visible_fraction = 0.0;  ///< points_on_object / points if every other object were removed.
  bool parked = false;            ///< Static scene vehicle (parked or stopped for the whole run).
  bool ignored = false;           ///< Evaluation ignores it (KITTI DontCare-like, too few points).
};

/// Per-point hit ids (same order as the Frame's PointCloud): >= 0 a GroundTruthObject id, or one
/// of the negative codes below.
enum HitId : std::int32_t {
  kHitGround = -1,
  kHitBuilding = -2,
  kHitObstacle = -3,
  kHitNothing = -4,
};

struct GroundTruthFrame {
  int index = 0;
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();  ///< LiDAR pose at sweep start.
  std::vector<GroundTruthObject> objects;
  std::vector<std::int32_t> point_hit_id;  ///< Optional; empty or one per point of the Frame.
};

}  // namespace slammot
