#pragma once
// Voxel-grid downsampling that keeps the first point falling in each voxel (a real measurement,
// not a centroid, as KISS-ICP does).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "slammot/odometry/voxel_index_table.hpp"

namespace slammot {

/// Reusable downsampler (keeps its hash table between calls to avoid allocation per scan).
class VoxelDownsampler {
 public:
  /// Writes to `kept` (cleared first) the entries of `candidates` (indices into `points`) that are
  /// the first of their voxel of edge `voxel_m`, in input order.
  void select(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& candidates,
              double voxel_m, std::vector<int>* kept);
  /// Same on all of `points`, returning the kept points.
  std::vector<Eigen::Vector3f> downsample(const std::vector<Eigen::Vector3f>& points,
                                          double voxel_m);

 private:
  VoxelIndexTable table_{1 << 15};
  std::vector<std::uint64_t> recent_;
};

}  // namespace slammot
