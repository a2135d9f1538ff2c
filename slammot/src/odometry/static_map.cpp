#include "slammot/odometry/static_map.hpp"

#include <stdexcept>

namespace slammot {

StaticMap::StaticMap(double voxel_m) : inv_voxel_(static_cast<float>(1.0 / voxel_m)) {
  if (!(voxel_m > 0.0)) throw std::invalid_argument("StaticMap: voxel_m must be > 0");
}

void StaticMap::add(const std::vector<Eigen::Vector3f>& points_world) {
  for (const Eigen::Vector3f& p : points_world) {
    if (!p.allFinite()) continue;
    bool inserted = false;
    table_.findOrInsert(packVoxelKey(voxelCoord(p.x(), inv_voxel_), voxelCoord(p.y(), inv_voxel_),
                                     voxelCoord(p.z(), inv_voxel_)),
                        static_cast<std::int32_t>(points_.size()), &inserted);
    if (inserted) points_.push_back(p);
  }
}

void StaticMap::clear() {
  table_.clear();
  points_.clear();
}

}  // namespace slammot
