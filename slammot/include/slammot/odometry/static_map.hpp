#pragma once
// The accumulated static map that the odometry hands out (world frame, one point per voxel, first
// come), for viewing (eval writes it as PCD). Unlike the local map it is never pruned.

#include <Eigen/Core>
#include <vector>

#include "slammot/odometry/voxel_index_table.hpp"

namespace slammot {

class StaticMap {
 public:
  explicit StaticMap(double voxel_m);
  /// Adds world points; a point whose voxel is already occupied (or that is not finite) is skipped.
  void add(const std::vector<Eigen::Vector3f>& points_world);
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  void clear();

 private:
  float inv_voxel_;
  VoxelIndexTable table_{1 << 16};
  std::vector<Eigen::Vector3f> points_;
};

}  // namespace slammot
