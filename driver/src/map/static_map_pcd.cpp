#include "driver/map/static_map_pcd.hpp"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace slammot::driver {

void writeStaticMapPcd(const std::filesystem::path& path,
                       const std::vector<Eigen::Vector3f>& points_world) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(points_world.size());
  for (const Eigen::Vector3f& p : points_world) cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  if (cloud.empty()) throw std::invalid_argument(path.string() + ": the static map is empty");
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  // PCL reports a failed open by an exception or a status, depending on the step.
  int status = -1;
  std::string why;
  try {
    status = pcl::io::savePCDFileBinary(tmp.string(), cloud);
  } catch (const std::exception& e) {
    why = std::string(" (") + e.what() + ")";
  }
  if (status != 0) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw std::runtime_error(path.string() + ": cannot write the PCD map" + why);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot move the PCD map into place");
  }
}

std::vector<Eigen::Vector3f> readPcdPoints(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path.string() + ": no such PCD file");
  // PCL's reader can crash on text that is no PCD at all: check the header's keys first.
  {
    std::ifstream in(path);
    std::string line;
    bool fields_xyz = false, data = false;
    for (int n = 0; n < 16 && !data && std::getline(in, line); ++n) {
      if (line.rfind("FIELDS x y z", 0) == 0) fields_xyz = true;
      if (line.rfind("DATA ", 0) == 0) data = true;
    }
    if (!fields_xyz || !data)
      throw std::runtime_error(path.string() + ": no PCD header with FIELDS x y z ... DATA");
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  int status = -1;
  try {
    status = pcl::io::loadPCDFile(path.string(), cloud);
  } catch (const std::exception&) {
    status = -1;
  }
  if (status != 0)
    throw std::runtime_error(path.string() + ": not a readable PCD file with x y z fields");
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const auto& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace slammot::driver
