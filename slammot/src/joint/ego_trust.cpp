#include "slammot/joint/ego_trust.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "slammot/core/angles.hpp"

namespace slammot {

double aspectAngle(const Eigen::Vector3d& sensor_world, const ObjectPoseBlock& object_pose) {
  const double dx = sensor_world.x() - object_pose[0];
  const double dy = sensor_world.y() - object_pose[1];
  const double bearing = (dx == 0.0 && dy == 0.0) ? M_PI : std::atan2(dy, dx);
  return wrapAngle(bearing - object_pose[3]);
}

double aspectChange(const Track& track, const SensorAtFrame& sensor_at) {
  if (track.nodes.size() < 2) return 0.0;
  const ObjectNode& newest = track.nodes.back();
  const std::optional<Eigen::Vector3d> s_newest = sensor_at(newest.frame_index);
  if (!s_newest) return 0.0;
  const double a_newest = aspectAngle(*s_newest, newest.pose);
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < track.nodes.size(); ++i) {
    const ObjectNode& n = track.nodes[i];
    if (n.detection_index < 0) continue;  // a predicted state says nothing of the detector
    const std::optional<Eigen::Vector3d> s = sensor_at(n.frame_index);
    if (!s) continue;
    worst = std::max(worst, std::abs(angleDiff(aspectAngle(*s, n.pose), a_newest)));
  }
  return worst;
}

int holdEgoOfTrack(ceres::Problem& problem, const Track& track, const HeldEgoBlock& held_block) {
  int rebound = 0;
  std::vector<ceres::ResidualBlockId> blocks;
  std::vector<double*> params;
  for (const ObjectNode& n : track.nodes) {
    // The problem refers to the track's blocks by mutable pointer; the track is not changed here.
    double* pose = const_cast<double*>(n.pose.data());
    if (!problem.HasParameterBlock(pose)) continue;
    blocks.clear();
    problem.GetResidualBlocksForParameterBlock(pose, &blocks);
    for (ceres::ResidualBlockId id : blocks) {
      problem.GetParameterBlocksForResidualBlock(id, &params);
      if (params.size() != 2 || params[0] != pose) continue;
      double* held = held_block(params[1]);
      if (held == nullptr) continue;
      // The problem owns both functions and counts their uses: adding the second use before
      // removing the first keeps them alive.
      auto* cost = const_cast<ceres::CostFunction*>(problem.GetCostFunctionForResidualBlock(id));
      auto* loss = const_cast<ceres::LossFunction*>(problem.GetLossFunctionForResidualBlock(id));
      problem.AddResidualBlock(cost, loss, pose, held);
      problem.RemoveResidualBlock(id);
      ++rebound;
    }
  }
  return rebound;
}

}  // namespace slammot
