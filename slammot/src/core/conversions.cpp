#include "slammot/core/conversions.hpp"

#include <cmath>

#include "slammot/core/angles.hpp"

namespace slammot {

double sumoAngleToEnuYaw(double angle_deg) {
  return wrapAngle(M_PI / 2.0 - angle_deg * M_PI / 180.0);
}

Box3 sumoToBox(const SumoVehiclePose& pose) {
  const double yaw = sumoAngleToEnuYaw(pose.angle_deg);
  const double slope = pose.slope_deg * M_PI / 180.0;
  const double half_l = 0.5 * pose.length_m;
  Box3 box;
  // The bumper sits at the front; going back L/2 along the (sloped) heading reaches the centre.
  box.center_m.x() = pose.front_bumper_m.x() - half_l * std::cos(slope) * std::cos(yaw);
  box.center_m.y() = pose.front_bumper_m.y() - half_l * std::cos(slope) * std::sin(yaw);
  box.center_m.z() = pose.front_bumper_m.z() - std::sin(slope) * half_l + 0.5 * pose.height_m;
  box.length_m = pose.length_m;
  box.width_m = pose.width_m;
  box.height_m = pose.height_m;
  box.yaw_rad = yaw;
  return box;
}

Eigen::Affine3d kittiRectFromVelo(const Eigen::Matrix3d& R_rect,
                                  const Eigen::Matrix<double, 3, 4>& Tr_velo_cam) {
  Eigen::Matrix4d R = Eigen::Matrix4d::Identity();
  R.topLeftCorner<3, 3>() = R_rect;
  Eigen::Matrix4d Tr = Eigen::Matrix4d::Identity();
  Tr.topRows<3>() = Tr_velo_cam;
  Eigen::Affine3d T;
  T.matrix() = R * Tr;
  return T;
}

Box3 kittiCameraToLidar(const KittiCameraBox& cam, const Eigen::Affine3d& T_rect_velo) {
  Box3 box;
  box.center_m = T_rect_velo.inverse(Eigen::Affine) * cam.bottom_center_rect_m;
  box.center_m.z() += 0.5 * cam.h_m;
  box.length_m = cam.l_m;
  box.width_m = cam.w_m;
  box.height_m = cam.h_m;
  box.yaw_rad = wrapAngle(-(cam.rotation_y_rad + M_PI / 2.0));
  return box;
}

KittiCameraBox kittiLidarToCamera(const Box3& box_velo, const Eigen::Affine3d& T_rect_velo) {
  Eigen::Vector3d bottom = box_velo.center_m;
  bottom.z() -= 0.5 * box_velo.height_m;
  KittiCameraBox cam;
  cam.bottom_center_rect_m = T_rect_velo * bottom;
  cam.h_m = box_velo.height_m;
  cam.w_m = box_velo.width_m;
  cam.l_m = box_velo.length_m;
  cam.rotation_y_rad = wrapAngle(-box_velo.yaw_rad - M_PI / 2.0);
  return cam;
}

}  // namespace slammot
