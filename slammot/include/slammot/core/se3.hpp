#pragma once
// Small SE(3) helpers on Eigen::Isometry3d (T_a_b maps points of frame b into frame a).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slammot {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The skew-symmetric matrix of v: hat(v) w = v x w.
Eigen::Matrix3d hat(const Eigen::Vector3d& v);
/// Pose from translation and roll/pitch/yaw (rotation = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3d poseFromXyzRpy(double x, double y, double z, double roll, double pitch,
                                 double yaw);
/// Exponential map of [rho; phi] (translation part first) to SE(3).
Eigen::Isometry3d expSE3(const Vector6d& xi);
/// Logarithm of SE(3): [rho; phi] with expSE3(logSE3(T)) == T.
Vector6d logSE3(const Eigen::Isometry3d& T);
/// Yaw of the pose's rotation (about z).
double yawOf(const Eigen::Isometry3d& T);
/// Rotation angle of T in radians, in [0, pi].
double rotationAngle(const Eigen::Isometry3d& T);
/// True when every entry is finite and the rotation is orthonormal to 1e-6.
bool isValidPose(const Eigen::Isometry3d& T);

}  // namespace slammot
