#include "eval/kitti/image_projection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "slammot/core/angles.hpp"

namespace slammot::eval {

Eigen::Matrix<double, 3, 8> cameraBoxCorners(const KittiCameraBox& box) {
  const double l2 = 0.5 * box.l_m, w2 = 0.5 * box.w_m, h = box.h_m;
  Eigen::Matrix<double, 3, 8> local;
  local.row(0) << l2, l2, -l2, -l2, l2, l2, -l2, -l2;
  local.row(1) << 0, 0, 0, 0, -h, -h, -h, -h;
  local.row(2) << w2, -w2, -w2, w2, w2, -w2, -w2, w2;
  const double c = std::cos(box.rotation_y_rad), s = std::sin(box.rotation_y_rad);
  Eigen::Matrix3d R_y;
  R_y << c, 0, s, 0, 1, 0, -s, 0, c;
  return (R_y * local).colwise() + box.bottom_center_rect_m;
}

std::optional<Eigen::Vector4d> projectBoxToImage(const KittiCameraBox& box,
                                                 const Eigen::Matrix<double, 3, 4>& P2,
                                                 const ImageSize& image, double near_m) {
  const Eigen::Matrix<double, 3, 8> corners = cameraBoxCorners(box);
  // Visible solid = box cut by z >= near: its vertices are the corners in front plus the points
  // where the 12 edges cross the near plane.
  static const int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                    {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  std::vector<Eigen::Vector3d> visible;
  for (int i = 0; i < 8; ++i)
    if (corners(2, i) >= near_m) visible.push_back(corners.col(i));
  for (const auto& e : kEdges) {
    const Eigen::Vector3d a = corners.col(e[0]), b = corners.col(e[1]);
    if ((a.z() < near_m) != (b.z() < near_m)) {
      const double t = (near_m - a.z()) / (b.z() - a.z());
      visible.push_back(a + t * (b - a));
    }
  }
  if (visible.empty()) return std::nullopt;
  double u0 = INFINITY, v0 = INFINITY, u1 = -INFINITY, v1 = -INFINITY;
  for (const auto& p : visible) {
    const Eigen::Vector3d q = P2 * p.homogeneous();
    if (!(q.z() > 0.0)) continue;
    const double u = q.x() / q.z(), v = q.y() / q.z();
    u0 = std::min(u0, u), u1 = std::max(u1, u);
    v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  if (!(u1 >= u0)) return std::nullopt;
  const double max_u = image.width_px - 1.0, max_v = image.height_px - 1.0;
  const Eigen::Vector4d clipped(std::clamp(u0, 0.0, max_u), std::clamp(v0, 0.0, max_v),
                                std::clamp(u1, 0.0, max_u), std::clamp(v1, 0.0, max_v));
  if (!(clipped[2] > clipped[0]) || !(clipped[3] > clipped[1])) return std::nullopt;
  return clipped;
}

double observationAlpha(const KittiCameraBox& box) {
  const Eigen::Vector3d& p = box.bottom_center_rect_m;
  return wrapAngle(box.rotation_y_rad - std::atan2(p.x(), p.z()));
}

}  // namespace slammot::eval
