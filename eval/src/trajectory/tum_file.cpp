#include "eval/trajectory/tum_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "eval/run_paths.hpp"
#include "slammot/core/se3.hpp"

namespace slammot::eval {

std::string formatTumTrajectory(const Trajectory& poses) {
  std::string out;
  char buf[256];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d& T = poses[i].T_world_ego;
    if (!std::isfinite(poses[i].stamp_s) || !isValidPose(T))
      throw std::invalid_argument("TUM trajectory: invalid stamp or pose at index " +
                                  std::to_string(i));
    Eigen::Quaterniond q(T.rotation());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const Eigen::Vector3d& t = T.translation();
    std::snprintf(buf, sizeof(buf), "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", poses[i].stamp_s,
                  t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
    out += buf;
  }
  return out;
}

void writeTumTrajectory(const std::filesystem::path& path, const Trajectory& poses) {
  writeFileAtomic(path, formatTumTrajectory(poses));
}

}  // namespace slammot::eval
