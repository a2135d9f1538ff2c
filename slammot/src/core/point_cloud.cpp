#include "slammot/core/point_cloud.hpp"

namespace slammot {

bool PointCloud::consistent() const {
  const std::size_t n = xyz_m.size();
  auto ok = [n](std::size_t m) { return m == 0 || m == n; };
  return ok(intensity.size()) && ok(time_offset_s.size()) && ok(ring.size());
}

void PointCloud::reserve(std::size_t n) {
  xyz_m.reserve(n);
  intensity.reserve(n);
  time_offset_s.reserve(n);
  ring.reserve(n);
}

void PointCloud::clear() {
  xyz_m.clear();
  intensity.clear();
  time_offset_s.clear();
  ring.clear();
}

}  // namespace slammot
