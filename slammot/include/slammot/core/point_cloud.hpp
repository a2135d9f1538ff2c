#pragma once
// A LiDAR sweep as parallel arrays, in the sensor frame at the sweep's reference time.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace slammot {

/// Structure of arrays: `xyz_m` is always filled; the other arrays are either empty or the same
/// length as `xyz_m` (checked by `consistent()`).
struct PointCloud {
  std::vector<Eigen::Vector3f> xyz_m;
  std::vector<float> intensity;  ///< Reflectance in [0, 1].
  std::vector<float>
      time_offset_s;  ///< Firing time relative to the sweep start (0 .. sweep period).
  std::vector<std::uint16_t> ring;  ///< Laser index, 0 = top beam.

  std::size_t size() const { return xyz_m.size(); }
  bool empty() const { return xyz_m.empty(); }
  bool consistent() const;
  void reserve(std::size_t n);
  void clear();
};

}  // namespace slammot
