#pragma once
// The local map of scan-to-map registration: world points in a voxel hash, at most
// `max_points_per_voxel` per voxel, stored in fixed blocks of one flat array so a voxel's points
// are contiguous (KISS-ICP's map layout, Vizzo et al., RA-L 2023). Each voxel also keeps the
// moments of every point offered to it and, refitted as they grow, a local plane (for the
// point-to-plane residual), so a single-scan map is not biased by the ring pattern.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "slammot/odometry/voxel_index_table.hpp"

namespace slammot {

/// Shape of a voxel's points (all points ever offered, not only the stored ones), from the
/// eigenvalues l0 <= l1 <= l2 of their covariance.
enum class VoxelShape : std::uint8_t {
  kUnknown,    ///< Fewer than 5 points so far.
  kPlanar,     ///< l1 >= (0.1 voxel)^2 and l0 <= l1 / 16: a plane (normal = eigenvector of l0).
  kLinear,     ///< l1 < (0.1 voxel)^2: a line, e.g. one far ring crossing the ground.
  kScattered,  ///< Neither (vegetation, corners).
};

struct VoxelPlane {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  ///< World frame.
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  VoxelShape shape = VoxelShape::kUnknown;
  bool planar() const { return shape == VoxelShape::kPlanar; }
};

/// A nearest-neighbour hit: the map point, its squared distance, and its voxel's plane.
struct MapNeighbor {
  Eigen::Vector3f point;
  float squared_distance = 0.0f;
  const VoxelPlane* plane = nullptr;
};

class VoxelHashMap {
 public:
  /// `voxel_m`: voxel edge; `min_point_spacing_m`: a new point closer than this to a point already
  /// in its voxel is not stored (keeps the voxel's samples spread out).
  VoxelHashMap(double voxel_m, int max_points_per_voxel, double min_point_spacing_m);

  /// Adds world points as samples (non-finite ones are skipped); with `update_planes` they also
  /// feed their voxels' plane moments.
  void addPoints(const std::vector<Eigen::Vector3f>& points_world, bool update_planes = true);
  /// Feeds points to the plane moments of voxels that already exist (others are ignored) without
  /// storing them: a dense scan sharpens the planes at the cost of one hash probe per run of
  /// consecutive points in the same voxel.
  void addPlaneSamples(const std::vector<Eigen::Vector3f>& points_world);
  /// Drops every voxel whose first point lies farther than `max_distance_m` from `center_world`.
  void removeFarFrom(const Eigen::Vector3d& center_world, double max_distance_m);
  /// Nearest stored point to `query` within `max_distance_m`. The search covers the voxels that the
  /// ball of radius min(max_distance_m, voxel) touches (at most 27). False when none is found.
  bool nearest(const Eigen::Vector3f& query, float max_distance_m, MapNeighbor* neighbor) const;

  /// Plane of the voxel containing `query` (any shape), or nullptr when that voxel is empty.
  const VoxelPlane* planeAt(const Eigen::Vector3f& query) const {
    const std::int32_t block = table_.find(packVoxelKey(voxelCoord(query.x(), inv_voxel_),
                                                        voxelCoord(query.y(), inv_voxel_),
                                                        voxelCoord(query.z(), inv_voxel_)));
    return block == VoxelIndexTable::kAbsent ? nullptr : &planes_[static_cast<std::size_t>(block)];
  }

  /// All stored points (copy), in no particular order.
  std::vector<Eigen::Vector3f> points() const;
  std::size_t numPoints() const { return num_points_; }
  std::size_t numVoxels() const { return table_.size(); }
  bool empty() const { return num_points_ == 0; }
  void clear();
  double voxelSize() const { return voxel_m_; }

 private:
  struct Moments {
    Eigen::Vector3f anchor = Eigen::Vector3f::Zero();  // first point; keeps float sums small
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();     // of (p - anchor)
    Eigen::Matrix3f sum_outer = Eigen::Matrix3f::Zero();
    int count = 0;
    int next_refit = 5;
  };
  std::int32_t allocateBlock(std::uint64_t key, const Eigen::Vector3f& anchor);
  void refit(std::size_t block);
  void accumulate(std::size_t block, const Eigen::Vector3f& sum_rel,
                  const Eigen::Matrix3f& outer_rel, int n);

  float voxel_m_;
  float inv_voxel_;
  int max_per_voxel_;
  float min_spacing_sq_;
  VoxelIndexTable table_;
  std::vector<Eigen::Vector3f> slots_;  // block b holds slots [b * max_per_voxel_, ...)
  std::vector<std::uint8_t> counts_;    // points in block b; 0 = free block
  std::vector<std::uint64_t> block_keys_;
  std::vector<Moments> moments_;
  std::vector<VoxelPlane> planes_;
  std::vector<std::int32_t> free_blocks_;
  std::size_t num_points_ = 0;
};

}  // namespace slammot
