#pragma once
// Frame/box conversions between SUMO, KITTI and our conventions (docs/frames-and-conventions.md).
// Each is one tested function.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "slammot/core/box3.hpp"

namespace slammot {

/// SUMO vehicle state as libsumo reports it.
struct SumoVehiclePose {
  Eigen::Vector3d front_bumper_m =
      Eigen::Vector3d::Zero();  ///< getPosition3D: front bumper centre.
  double angle_deg = 0.0;       ///< getAngle: navigation heading, 0 = north, clockwise.
  double slope_deg = 0.0;       ///< getSlope: positive uphill.
  double length_m = 5.0;
  double width_m = 1.8;
  double height_m = 1.5;
};

/// yaw_ENU = pi/2 - angle (docs/frames-and-conventions.md, "SUMO"), wrapped to [-pi, pi).
double sumoAngleToEnuYaw(double angle_deg);
/// Centre box in the SUMO network frame (ENU): centre = front - (L/2) heading, z = z_front -
/// sin(slope) L/2 + H/2. On a slope the horizontal offset is (L/2) cos(slope), the exact geometry
/// (the usual approximation drops the cosine; the difference is 3 mm at 5% grade).
Box3 sumoToBox(const SumoVehiclePose& pose);

/// A KITTI label box: bottom centre in the rectified camera frame, h/w/l, rotation_y.
struct KittiCameraBox {
  Eigen::Vector3d bottom_center_rect_m = Eigen::Vector3d::Zero();
  double h_m = 0.0;
  double w_m = 0.0;
  double l_m = 0.0;
  double rotation_y_rad = 0.0;
};

/// T_rect_velo = R_rect (padded to 4x4) * Tr_velo_cam (padded): maps LiDAR points to the rectified
/// camera frame. Affine, not Isometry: the printed calibration is only orthonormal to ~1e-7, and
/// the round trip camera -> LiDAR -> camera must be exact, so inverses use the full matrix.
Eigen::Affine3d kittiRectFromVelo(const Eigen::Matrix3d& R_rect,
                                  const Eigen::Matrix<double, 3, 4>& Tr_velo_cam);
/// Camera label box -> LiDAR centre box: centre = T_rect_velo^-1 * bottom + h/2 along LiDAR z (the
/// camera's -y); yaw_lidar = -(ry + pi/2).
Box3 kittiCameraToLidar(const KittiCameraBox& cam, const Eigen::Affine3d& T_rect_velo);
/// Exact inverse of kittiCameraToLidar.
KittiCameraBox kittiLidarToCamera(const Box3& box_velo, const Eigen::Affine3d& T_rect_velo);

}  // namespace slammot
