#include "slammot/joint/ego_prediction.hpp"

#include "slammot/core/se3.hpp"

namespace slammot {

Eigen::Isometry3d predictEgoConstantVelocity(const StampedPose& prev, const StampedPose& last,
                                             double stamp_s) {
  const double dt = last.stamp_s - prev.stamp_s;
  if (!(dt > 0.0) || !isValidPose(prev.T_world_ego) || !isValidPose(last.T_world_ego))
    return last.T_world_ego;
  const Vector6d twist = logSE3(prev.T_world_ego.inverse() * last.T_world_ego) / dt;
  const Eigen::Isometry3d T = last.T_world_ego * expSE3(twist * (stamp_s - last.stamp_s));
  return isValidPose(T) ? T : last.T_world_ego;
}

}  // namespace slammot
