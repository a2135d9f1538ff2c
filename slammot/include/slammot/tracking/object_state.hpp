#pragma once
// Object state of the factor graph: pose block O = (x, y, z, yaw) and velocity block
// V = (v, omega) (Eq. 11-12), stored as plain arrays so Ceres can use them as parameter blocks.

#include <array>

#include <Eigen/Core>

namespace slammot {

inline constexpr int kObjectPoseSize = 4;      ///< x_m, y_m, z_m, yaw_rad (world frame).
inline constexpr int kObjectVelocitySize = 2;  ///< v_mps along the heading, omega_radps about z.

using ObjectPoseBlock = std::array<double, kObjectPoseSize>;
using ObjectVelocityBlock = std::array<double, kObjectVelocitySize>;

/// Full CTRV state (x, y, z, yaw, v, omega).
struct CtrvState {
  ObjectPoseBlock pose{0.0, 0.0, 0.0, 0.0};
  ObjectVelocityBlock velocity{0.0, 0.0};

  double x() const { return pose[0]; }
  double y() const { return pose[1]; }
  double z() const { return pose[2]; }
  double yaw() const { return pose[3]; }
  double v() const { return velocity[0]; }
  double omega() const { return velocity[1]; }
  Eigen::Vector3d position() const { return {pose[0], pose[1], pose[2]}; }
};

}  // namespace slammot
