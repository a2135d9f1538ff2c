#pragma once
// Input selection before registration: finite points in the range band, and the dynamic-point
// filter (points inside inflated object boxes are left out of registration and of the maps).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "slammot/core/box3.hpp"
#include "slammot/core/point_cloud.hpp"

namespace slammot {

/// Writes to `indices` (cleared first) the points of `cloud` that are finite with range in
/// [min_range_m, max_range_m].
void selectValidPoints(const PointCloud& cloud, double min_range_m, double max_range_m,
                       std::vector<int>* indices);

class BoxSetFilter;
/// Removes from `indices` the points of `points` inside a box of `filter`; returns how many.
int removePointsInBoxes(const std::vector<Eigen::Vector3f>& points, const BoxSetFilter& filter,
                        std::vector<int>* indices);

/// Point-in-box test against a fixed set of boxes, each inflated by `margin_m` (Box3::contains
/// semantics), for many points: a 1 m bird's-eye grid over the boxes' extent lists which boxes
/// can hold a point in each cell, so most points cost one bounds check.
class BoxSetFilter {
 public:
  BoxSetFilter(const std::vector<Box3>& boxes, double margin_m);
  /// True when `p` lies in at least one inflated box. Non-finite boxes are ignored.
  bool inAnyBox(const Eigen::Vector3f& p) const;
  bool empty() const { return boxes_.empty(); }

 private:
  struct Prepared {
    Eigen::Vector3d center;
    double cos_yaw, sin_yaw, half_l, half_w, half_h;
  };
  bool inBox(const Prepared& b, const Eigen::Vector3d& p) const;

  std::vector<Prepared> boxes_;
  // Grid over [min_x, min_x + nx) x [min_y, min_y + ny) metres; cell -> boxes touching it.
  float min_x_ = 0.0f, min_y_ = 0.0f, inv_cell_ = 1.0f;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;
};

/// 1 where points[i] lies inside any of `boxes` inflated by margin_m, else 0.
std::vector<std::uint8_t> pointsInBoxesMask(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<Box3>& boxes, double margin_m);

}  // namespace slammot
