#pragma once
// Rotating multi-beam LiDAR cast into a Scene with Embree ray packets (rtcIntersect8: blocks of 8
// columns, one packet per ring across them; parts of 64 columns taken by free TBB workers, joined
// in column order). Sweep motion: each column fires from the sensor pose interpolated between
// sweep start and end, at Embree ray time column / steps, so moving objects are where they are at
// that instant (motion blur).

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "sim/lidar/lidar_config.hpp"
#include "sim/lidar/scene.hpp"
#include "slammot/core/point_cloud.hpp"

namespace slammot::sim {

struct ScanConstants;  // lidar_cast.hpp: what the column cast shares within one scan
struct ReturnSink;     // lidar_cast.hpp: where a part of the sweep writes its kept returns
struct CastScratch;    // lidar_cast.hpp: what a part of the sweep reuses between blocks

/// One scan: the emitted points plus the per-ray record the visibility pass re-uses.
struct ScanResult {
  PointCloud points;                 ///< Sensor frame at sweep start.
  std::vector<std::int32_t> hit_id;  ///< Per point: object id >= 0 or a negative HitId.
  /// Per ray (index column * rings + ring), before noise and drop-out:
  std::vector<std::int32_t> ray_hit;  ///< What the ray hit first (kHitNothing for none).
  std::vector<float> ray_range_m;     ///< Distance to that hit (max range when none).
  /// Per column: sensor pose at the column's firing time (world frame).
  std::vector<Eigen::Isometry3d> T_world_sensor_column;
  /// Scratch of the cast, reused between scans: the kept returns of parts 1.. of the sweep (part 0
  /// writes straight into points and hit_id).
  std::vector<PointCloud> part_points;
  std::vector<std::vector<std::int32_t>> part_hit_id;
};

class LidarScanner {
 public:
  explicit LidarScanner(LidarConfig config);

  const LidarConfig& config() const { return config_; }
  /// Firing time of a column relative to sweep start.
  double columnTime_s(int column) const;
  /// Azimuth of a column in the sensor frame (rad, CCW from x): starts behind (pi) and turns
  /// clockwise like a Velodyne seen from above.
  double columnAzimuth_rad(int column) const;
  /// Unit ray direction in the sensor frame.
  Eigen::Vector3d direction(int column, int ring) const;

  /// Casts one sweep. `T_world_sensor_end` is the pose one sweep period later; `seed` drives the
  /// range noise and drop-out through a counter-based hash, so results do not depend on threads.
  void scan(const Scene& scene, const Eigen::Isometry3d& T_world_sensor_start,
            const Eigen::Isometry3d& T_world_sensor_end, std::uint64_t seed, ScanResult& out) const;

 private:
  /// Casts the rays of columns c0 .. c0 + kPacket - 1 (fewer at the end of the sweep), then shades
  /// them column by column.
  void castBlock(const ScanConstants& k, int c0, ReturnSink& sink, CastScratch& scratch,
                 ScanResult& out) const;
  /// Shades and records column `c`'s rays (lane `lane` of the block's packets) into out.ray_* and
  /// appends its kept returns to `sink`.
  void shadeColumn(const ScanConstants& k, int c, const Eigen::Isometry3d& T_c,
                   const CastScratch& scratch, int lane, ReturnSink& sink, ScanResult& out) const;
  /// Appends the `kept` returns of parts 1.. to part 0's in out.points and out.hit_id.
  void joinParts(const std::vector<std::size_t>& kept, ScanResult& out) const;

  LidarConfig config_;
  std::vector<float> cos_el_, sin_el_, cos_az_, sin_az_;
};

/// Pose at fraction `s` in [0, 1] between two poses (linear translation, slerp rotation).
Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& T0, const Eigen::Isometry3d& T1,
                                  double s);

}  // namespace slammot::sim
