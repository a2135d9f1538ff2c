#pragma once
// KITTI velodyne scans: little-endian float32 records (x, y, z, reflectance), LiDAR frame, metres.

#include <filesystem>
#include <string>
#include <string_view>

#include "slammot/core/point_cloud.hpp"

namespace slammot::eval {

/// Bytes of one .bin scan -> cloud with xyz_m and intensity filled. Throws KittiParseError naming
/// `source` for an empty buffer, a size that is not a multiple of 16 bytes (a cut file) or a
/// non-finite coordinate (naming its point index and byte offset).
PointCloud parseVelodyneBin(std::string_view bytes, const std::string& source);
/// Reads `path` (std::runtime_error when it cannot be opened) and parses it.
PointCloud readVelodyneBin(const std::filesystem::path& path);
/// The .bin bytes of `cloud` (reflectance 0 where the cloud has no intensity).
std::string formatVelodyneBin(const PointCloud& cloud);
/// Writes atomically; throws std::invalid_argument for an inconsistent cloud.
void writeVelodyneBin(const std::filesystem::path& path, const PointCloud& cloud);

}  // namespace slammot::eval
