#include "slammot/odometry/scan_filter.hpp"

#include <cmath>

namespace slammot {

void selectValidPoints(const PointCloud& cloud, double min_range_m, double max_range_m,
                       std::vector<int>* indices) {
  indices->clear();
  indices->reserve(cloud.size());
  const float min_sq = static_cast<float>(min_range_m * min_range_m);
  const float max_sq = static_cast<float>(max_range_m * max_range_m);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.xyz_m[i];
    const float r2 = p.squaredNorm();  // NaN or inf fails both comparisons below
    if (r2 >= min_sq && r2 <= max_sq) indices->push_back(static_cast<int>(i));
  }
}

BoxSetFilter::BoxSetFilter(const std::vector<Box3>& boxes, double margin_m) {
  boxes_.reserve(boxes.size());
  double lo_x = 0.0, lo_y = 0.0, hi_x = 0.0, hi_y = 0.0;
  std::vector<Eigen::Vector4d> extents;  // per box: BEV axis-aligned bounds
  for (const Box3& b : boxes) {
    if (!b.allFinite() || !std::isfinite(margin_m)) continue;
    Prepared p;
    p.center = b.center_m;
    p.cos_yaw = std::cos(b.yaw_rad);
    p.sin_yaw = std::sin(b.yaw_rad);
    p.half_l = 0.5 * b.length_m + margin_m;
    p.half_w = 0.5 * b.width_m + margin_m;
    p.half_h = 0.5 * b.height_m + margin_m;
    if (p.half_l < 0.0 || p.half_w < 0.0 || p.half_h < 0.0) continue;
    // Rotated rectangle's axis-aligned half extents, padded so rounding never loses a point.
    const double ex = std::abs(p.cos_yaw) * p.half_l + std::abs(p.sin_yaw) * p.half_w + 1e-3;
    const double ey = std::abs(p.sin_yaw) * p.half_l + std::abs(p.cos_yaw) * p.half_w + 1e-3;
    const Eigen::Vector4d e(p.center.x() - ex, p.center.y() - ey, p.center.x() + ex,
                            p.center.y() + ey);
    if (boxes_.empty()) {
      lo_x = e[0], lo_y = e[1], hi_x = e[2], hi_y = e[3];
    } else {
      lo_x = std::min(lo_x, e[0]), lo_y = std::min(lo_y, e[1]);
      hi_x = std::max(hi_x, e[2]), hi_y = std::max(hi_y, e[3]);
    }
    extents.push_back(e);
    boxes_.push_back(p);
  }
  if (boxes_.empty()) return;
  // Cells of 1 m; a huge box set degrades to a coarser grid rather than a huge allocation.
  const double cell = std::max(1.0, std::max(hi_x - lo_x, hi_y - lo_y) / 1024.0);
  min_x_ = static_cast<float>(std::floor(lo_x));
  min_y_ = static_cast<float>(std::floor(lo_y));
  inv_cell_ = static_cast<float>(1.0 / cell);
  nx_ = static_cast<int>(std::ceil((hi_x - min_x_) / cell)) + 1;
  ny_ = static_cast<int>(std::ceil((hi_y - min_y_) / cell)) + 1;
  cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  for (std::size_t k = 0; k < extents.size(); ++k) {
    const Eigen::Vector4d& e = extents[k];
    const int x0 = static_cast<int>((e[0] - min_x_) / cell),
              x1 = static_cast<int>((e[2] - min_x_) / cell);
    const int y0 = static_cast<int>((e[1] - min_y_) / cell),
              y1 = static_cast<int>((e[3] - min_y_) / cell);
    for (int ix = std::max(0, x0); ix <= std::min(nx_ - 1, x1); ++ix) {
      for (int iy = std::max(0, y0); iy <= std::min(ny_ - 1, y1); ++iy) {
        cells_[static_cast<std::size_t>(ix) * static_cast<std::size_t>(ny_) +
               static_cast<std::size_t>(iy)]
            .push_back(static_cast<int>(k));
      }
    }
  }
}

bool BoxSetFilter::inBox(const Prepared& b, const Eigen::Vector3d& p) const {
  // Same arithmetic as Box3::contains, so both agree exactly.
  const Eigen::Vector3d d = p - b.center;
  const double along = b.cos_yaw * d.x() + b.sin_yaw * d.y();
  const double across = -b.sin_yaw * d.x() + b.cos_yaw * d.y();
  return std::abs(along) <= b.half_l && std::abs(across) <= b.half_w && std::abs(d.z()) <= b.half_h;
}

bool BoxSetFilter::inAnyBox(const Eigen::Vector3f& pf) const {
  if (boxes_.empty()) return false;
  const float fx = (pf.x() - min_x_) * inv_cell_;
  const float fy = (pf.y() - min_y_) * inv_cell_;
  if (!(fx >= 0.0f && fy >= 0.0f && fx < static_cast<float>(nx_) && fy < static_cast<float>(ny_)))
    return false;
  const auto& cell = cells_[static_cast<std::size_t>(fx) * static_cast<std::size_t>(ny_) +
                            static_cast<std::size_t>(fy)];
  if (cell.empty()) return false;
  const Eigen::Vector3d p = pf.cast<double>();
  for (const int k : cell) {
    if (inBox(boxes_[static_cast<std::size_t>(k)], p)) return true;
  }
  return false;
}

int removePointsInBoxes(const std::vector<Eigen::Vector3f>& points, const BoxSetFilter& filter,
                        std::vector<int>* indices) {
  if (filter.empty()) return 0;
  std::size_t kept = 0;
  for (const int i : *indices) {
    if (!filter.inAnyBox(points[static_cast<std::size_t>(i)])) (*indices)[kept++] = i;
  }
  const int removed = static_cast<int>(indices->size() - kept);
  indices->resize(kept);
  return removed;
}

std::vector<std::uint8_t> pointsInBoxesMask(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<Box3>& boxes, double margin_m) {
  const BoxSetFilter filter(boxes, margin_m);
  std::vector<std::uint8_t> mask(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) mask[i] = filter.inAnyBox(points[i]) ? 1 : 0;
  return mask;
}

}  // namespace slammot
