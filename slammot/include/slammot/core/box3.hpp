#pragma once
// A yawed 3D box: the one box type shared by the simulator, the core and the evaluation.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slammot {

/// Centre-based box. `length_m` lies along the heading (yaw), `width_m` across it, `height_m` along
/// z. Yaw is about +z, counter-clockwise from the frame's x axis (ENU in the world, x-forward in
/// the sensor frame). Which frame the box lives in is said by the name of the variable holding it.
struct Box3 {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  double length_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
  double yaw_rad = 0.0;

  Eigen::Vector3d size_m() const { return {length_m, width_m, height_m}; }
  /// Unit heading vector in the box's frame (z = 0).
  Eigen::Vector3d heading() const;
  /// BEV corners, counter-clockwise, starting at front-left: (+l/2, +w/2) rotated by yaw.
  Eigen::Matrix<double, 2, 4> cornersBev() const;
  /// True when `p` (same frame) lies inside the box inflated by `margin_m` on every side.
  bool contains(const Eigen::Vector3d& p, double margin_m = 0.0) const;
  bool allFinite() const;
};

/// Box expressed in frame a, given the box in frame b (yaw rotates with the transform's yaw; the
/// transforms used here are near-level, so roll/pitch of the box are dropped).
Box3 transformBox(const Eigen::Isometry3d& T_a_b, const Box3& box_b);

}  // namespace slammot
