#pragma once
// The odometry's accumulated static map as a PCD file (PCL's binary format), for viewing in
// standard tools (pcl_viewer, CloudCompare, Open3D).

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace slammot::driver {

/// Writes the points (world frame of the method) to `path` atomically (temporary file + rename).
/// Throws std::invalid_argument for an empty map (PCL writes none) and std::runtime_error naming
/// the path when the file cannot be written.
void writeStaticMapPcd(const std::filesystem::path& path,
                       const std::vector<Eigen::Vector3f>& points_world);

/// Reads a PCD file's xyz points (for tests and tools); throws std::runtime_error naming the path.
std::vector<Eigen::Vector3f> readPcdPoints(const std::filesystem::path& path);

}  // namespace slammot::driver
