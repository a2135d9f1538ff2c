#pragma once
// Per-point firing times beside the velodyne scans: `velodyne_point_times/<seq>/<frame>.bin`,
// one little-endian float32 per point of the scan of the same name (seconds from the sweep
// start, PointCloud::time_offset_s). The KITTI .bin record (x, y, z, reflectance) has no time,
// so a replay of those alone cannot deskew; `slammot export` writes these and `slammot kitti`
// reads them when present, so the replay's odometry deskews the scans as `slammot run` does.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace slammot::eval {

/// The folder of a sequence's time files under a KITTI root.
std::filesystem::path pointTimesDir(const std::filesystem::path& root, const std::string& seq);

/// Bytes -> times; throws KittiParseError naming `source` when the size is not 4 bytes a point
/// of a `num_points`-point scan or a time is not finite.
std::vector<float> parsePointTimes(std::string_view bytes, std::size_t num_points,
                                   const std::string& source);
std::vector<float> readPointTimes(const std::filesystem::path& path, std::size_t num_points);
/// Writes atomically (little-endian float32).
void writePointTimes(const std::filesystem::path& path, const std::vector<float>& times_s);

}  // namespace slammot::eval
