#include "slammot/core/box3.hpp"

#include <cmath>

#include "slammot/core/angles.hpp"
#include "slammot/core/se3.hpp"

namespace slammot {

Eigen::Vector3d Box3::heading() const { return {std::cos(yaw_rad), std::sin(yaw_rad), 0.0}; }

Eigen::Matrix<double, 2, 4> Box3::cornersBev() const {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  const double hl = 0.5 * length_m;
  const double hw = 0.5 * width_m;
  // Local corners counter-clockwise: front-left, rear-left, rear-right, front-right.
  const double lx[4] = {hl, -hl, -hl, hl};
  const double ly[4] = {hw, hw, -hw, -hw};
  Eigen::Matrix<double, 2, 4> out;
  for (int i = 0; i < 4; ++i) {
    out(0, i) = center_m.x() + c * lx[i] - s * ly[i];
    out(1, i) = center_m.y() + s * lx[i] + c * ly[i];
  }
  return out;
}

bool Box3::contains(const Eigen::Vector3d& p, double margin_m) const {
  const Eigen::Vector3d d = p - center_m;
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  const double along = c * d.x() + s * d.y();
  const double across = -s * d.x() + c * d.y();
  return std::abs(along) <= 0.5 * length_m + margin_m &&
         std::abs(across) <= 0.5 * width_m + margin_m &&
         std::abs(d.z()) <= 0.5 * height_m + margin_m;
}

bool Box3::allFinite() const {
  return center_m.allFinite() && std::isfinite(length_m) && std::isfinite(width_m) &&
         std::isfinite(height_m) && std::isfinite(yaw_rad);
}

Box3 transformBox(const Eigen::Isometry3d& T_a_b, const Box3& box_b) {
  Box3 box_a = box_b;
  box_a.center_m = T_a_b * box_b.center_m;
  box_a.yaw_rad = wrapAngle(box_b.yaw_rad + yawOf(T_a_b));
  return box_a;
}

}  // namespace slammot
