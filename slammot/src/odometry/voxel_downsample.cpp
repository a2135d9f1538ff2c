#include "slammot/odometry/voxel_downsample.hpp"

#include <cstdint>

namespace slammot {

void VoxelDownsampler::select(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<int>& candidates, double voxel_m,
                              std::vector<int>* kept) {
  kept->clear();
  table_.clear();
  const float inv = static_cast<float>(1.0 / voxel_m);
  // Nearby points (along a ring, or in the next firing column) mostly share voxels: a small
  // direct-mapped cache of keys already taken, resident in L1, answers most of them without a
  // probe of the big table.
  constexpr std::size_t kCache = 1024;
  recent_.assign(kCache, ~0ull);
  for (const int i : candidates) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
    if (!p.allFinite()) continue;
    const std::uint64_t key =
        packVoxelKey(voxelCoord(p.x(), inv), voxelCoord(p.y(), inv), voxelCoord(p.z(), inv));
    std::uint64_t& cached = recent_[static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 54)];
    if (cached == key) continue;
    cached = key;
    bool inserted = false;
    table_.findOrInsert(key, i, &inserted);
    if (inserted) kept->push_back(i);
  }
}

std::vector<Eigen::Vector3f> VoxelDownsampler::downsample(
    const std::vector<Eigen::Vector3f>& points, double voxel_m) {
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<int> kept;
  select(points, all, voxel_m, &kept);
  std::vector<Eigen::Vector3f> out;
  out.reserve(kept.size());
  for (const int i : kept) out.push_back(points[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace slammot
