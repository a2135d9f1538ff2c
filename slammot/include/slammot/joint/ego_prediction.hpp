#pragma once
// Constant-velocity prediction of the ego pose, used where the pipeline needs a pose before the
// odometry has run (dynamic-point removal) or when the odometry gives nothing usable.

#include <Eigen/Geometry>

#include "slammot/core/trajectory.hpp"

namespace slammot {

/// T_last exp(xi (stamp_s - t_last)), xi = log(T_prev^-1 T_last) / (t_last - t_prev): the last
/// body twist held. Returns T_last when the stamps give no usable step.
Eigen::Isometry3d predictEgoConstantVelocity(const StampedPose& prev, const StampedPose& last,
                                             double stamp_s);

}  // namespace slammot
