#include "eval/kitti/oxts_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "eval/run_paths.hpp"

namespace slammot::eval {

namespace {

// As oxts.cpp: the devkit's Mercator projection on the WGS84 equatorial radius.
constexpr double kEarthRadiusM = 6378137.0;
constexpr double kDegToRad = M_PI / 180.0;
constexpr double kGravityMps2 = 9.81;

/// Central differences of `values` over `stamps` (one-sided at the ends, zero for one value).
template <typename V>
std::vector<V> differences(const std::vector<V>& values, const std::vector<double>& stamps,
                           const V& zero) {
  const std::size_t n = values.size();
  std::vector<V> out(n, zero);
  for (std::size_t i = 0; n > 1 && i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    out[i] = (values[b] - values[a]) / (stamps[b] - stamps[a]);
  }
  return out;
}

/// Body angular rates: the rotation from the previous to the next pose, over their time apart.
std::vector<Eigen::Vector3d> angularRates(const std::vector<Eigen::Isometry3d>& T,
                                          const std::vector<double>& stamps) {
  const std::size_t n = T.size();
  std::vector<Eigen::Vector3d> out(n, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; n > 1 && i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    const Eigen::AngleAxisd step(T[a].linear().transpose() * T[b].linear());
    out[i] = step.axis() * step.angle() / (stamps[b] - stamps[a]);
  }
  return out;
}

void setVector(OxtsRecord& r, std::size_t first, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) r.values[first + static_cast<std::size_t>(k)] = v[k];
}

}  // namespace

std::vector<OxtsRecord> imuPosesToOxts(const std::vector<Eigen::Isometry3d>& T_world_imu,
                                       const std::vector<double>& stamps_s,
                                       const OxtsOrigin& origin) {
  if (T_world_imu.size() != stamps_s.size())
    throw std::invalid_argument("oxts: " + std::to_string(T_world_imu.size()) + " poses for " +
                                std::to_string(stamps_s.size()) + " stamps");
  for (std::size_t i = 1; i < stamps_s.size(); ++i)
    if (!(stamps_s[i] > stamps_s[i - 1]))
      throw std::invalid_argument("oxts: stamp " + std::to_string(i) + " does not increase");
  std::vector<OxtsRecord> out;
  if (T_world_imu.empty()) return out;
  const double scale = std::cos(origin.lat_deg * kDegToRad);  // latToScale at the first record
  const double er = scale * kEarthRadiusM;
  const Eigen::Vector3d m0(er * origin.lon_deg * kDegToRad,
                           er * std::log(std::tan((90.0 + origin.lat_deg) * M_PI / 360.0)),
                           origin.alt_m);
  std::vector<Eigen::Vector3d> positions;
  for (const auto& T : T_world_imu) positions.push_back(T.translation());
  const std::vector<Eigen::Vector3d> v_world =
      differences(positions, stamps_s, Eigen::Vector3d::Zero().eval());
  const std::vector<Eigen::Vector3d> a_world =
      differences(v_world, stamps_s, Eigen::Vector3d::Zero().eval());
  const std::vector<Eigen::Vector3d> w_body = angularRates(T_world_imu, stamps_s);
  for (std::size_t i = 0; i < T_world_imu.size(); ++i) {
    OxtsRecord r;
    // The inverse of latlonToMercator, with the first pose at the origin's Mercator point.
    const Eigen::Vector3d m = m0 + positions[i] - positions[0];
    r.lon_deg = m.x() / er / kDegToRad;
    r.lat_deg = (2.0 * std::atan(std::exp(m.y() / er)) - M_PI / 2.0) / kDegToRad;
    r.alt_m = m.z();
    const Eigen::Matrix3d R = T_world_imu[i].linear();  // Rz(yaw) Ry(pitch) Rx(roll)
    r.yaw_rad = std::atan2(R(1, 0), R(0, 0));
    r.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    r.roll_rad = std::atan2(R(2, 1), R(2, 2));
    const Eigen::Matrix3d R_heading =
        Eigen::AngleAxisd(r.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d accel = a_world[i] + Eigen::Vector3d(0.0, 0.0, kGravityMps2);
    r.values = {r.lat_deg,   r.lon_deg, r.alt_m,        r.roll_rad,
                r.pitch_rad, r.yaw_rad, v_world[i].y(), v_world[i].x()};  // vn, ve
    setVector(r, 8, R_heading.transpose() * v_world[i]);      // vf vl vu: level, along the heading
    setVector(r, 11, R.transpose() * accel);                  // ax ay az: the IMU's axes
    setVector(r, 14, R_heading.transpose() * accel);          // af al au
    setVector(r, 17, w_body[i]);                              // wx wy wz
    setVector(r, 20, R_heading.transpose() * R * w_body[i]);  // wf wl wu
    const double status[] = {0.01, 0.01, 4, 10, 4, 4, 0};     // accuracies (m, m/s), modes
    for (std::size_t k = 0; k < 7; ++k) r.values[23 + k] = status[k];
    out.push_back(r);
  }
  return out;
}

std::vector<OxtsRecord> lidarPosesToOxts(const std::vector<Eigen::Isometry3d>& T_world_velo,
                                         const std::vector<double>& stamps_s,
                                         const KittiCalib& calib, const OxtsOrigin& origin) {
  Eigen::Isometry3d T_velo_imu = Eigen::Isometry3d::Identity();
  T_velo_imu.matrix().topRows<3>() = calib.Tr_imu_velo;
  std::vector<Eigen::Isometry3d> T_world_imu;
  for (const auto& T : T_world_velo) T_world_imu.push_back(T * T_velo_imu);
  return imuPosesToOxts(T_world_imu, stamps_s, origin);
}

std::string formatOxts(const std::vector<OxtsRecord>& records) {
  std::string out;
  char buf[64];
  for (const OxtsRecord& r : records) {
    for (std::size_t k = 0; k < 30; ++k) {
      const char* format = k < 2    ? "%.12f"
                           : k == 2 ? "%.6f"
                           : k < 6  ? "%.12f"
                           : k < 25 ? "%.6f"
                                    : "%.0f";
      std::snprintf(buf, sizeof buf, format, r.values[k]);
      out += (k ? " " : "") + std::string(buf);
    }
    out += "\n";
  }
  return out;
}

void writeOxts(const std::filesystem::path& file, const std::vector<OxtsRecord>& records) {
  writeFileAtomic(file, formatOxts(records));
}

}  // namespace slammot::eval
