#include "eval/kitti/velodyne.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "eval/kitti/parse_error.hpp"
#include "eval/run_paths.hpp"
#include "text_table.hpp"

namespace slammot::eval {

namespace {
constexpr std::size_t kRecordBytes = 4 * sizeof(float);
static_assert(sizeof(float) == 4, "KITTI scans are float32");

bool hostIsLittleEndian() {
  const std::uint32_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}
}  // namespace

PointCloud parseVelodyneBin(std::string_view bytes, const std::string& source) {
  if (!hostIsLittleEndian()) throw std::runtime_error("velodyne reader needs a little-endian host");
  if (bytes.empty()) throw KittiParseError(source, 0, 0, "empty scan (0 bytes)");
  if (bytes.size() % kRecordBytes != 0) {
    throw KittiParseError(source, 0, 0,
                          "size " + std::to_string(bytes.size()) +
                              " bytes is not a multiple of 16 (x, y, z, reflectance float32): "
                              "truncated or not a velodyne scan");
  }
  const std::size_t n = bytes.size() / kRecordBytes;
  PointCloud cloud;
  cloud.xyz_m.resize(n);
  cloud.intensity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    float rec[4];
    std::memcpy(rec, bytes.data() + i * kRecordBytes, kRecordBytes);
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(rec[k])) {
        throw KittiParseError(source, 0, 0,
                              "non-finite value in point " + std::to_string(i) + " (byte " +
                                  std::to_string(i * kRecordBytes + 4 * k) + ")");
      }
    }
    cloud.xyz_m[i] = Eigen::Vector3f(rec[0], rec[1], rec[2]);
    cloud.intensity[i] = rec[3];
  }
  return cloud;
}

PointCloud readVelodyneBin(const std::filesystem::path& path) {
  return parseVelodyneBin(kitti_detail::readFileBytes(path), path.string());
}

std::string formatVelodyneBin(const PointCloud& cloud) {
  if (!cloud.consistent()) throw std::invalid_argument("writeVelodyneBin: inconsistent cloud");
  if (!hostIsLittleEndian()) throw std::runtime_error("velodyne writer needs a little-endian host");
  std::string bytes(cloud.size() * kRecordBytes, '\0');
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float rec[4] = {cloud.xyz_m[i].x(), cloud.xyz_m[i].y(), cloud.xyz_m[i].z(),
                          cloud.intensity.empty() ? 0.0f : cloud.intensity[i]};
    std::memcpy(bytes.data() + i * kRecordBytes, rec, kRecordBytes);
  }
  return bytes;
}

void writeVelodyneBin(const std::filesystem::path& path, const PointCloud& cloud) {
  writeFileAtomic(path, formatVelodyneBin(cloud));
}

}  // namespace slammot::eval
