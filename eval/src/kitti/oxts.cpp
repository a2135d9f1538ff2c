#include "eval/kitti/oxts.hpp"

#include <cmath>
#include <stdexcept>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/poses.hpp"
#include "text_table.hpp"

namespace slammot::eval {

namespace {
// Earth radius of the devkit's Mercator projection (WGS84 equatorial), metres.
constexpr double kEarthRadiusM = 6378137.0;
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

std::vector<OxtsRecord> parseOxts(std::string_view text, const std::string& source) {
  kitti_detail::TextTable t(text, source);
  if (t.blank()) throw KittiParseError(source, 1, 1, "empty oxts file");
  std::vector<OxtsRecord> records;
  while (t.next()) {
    t.expectColumns(30, "oxts record");
    OxtsRecord rec;
    for (std::size_t i = 0; i < 30; ++i) rec.values[i] = t.number(i);
    rec.lat_deg = rec.values[0];
    rec.lon_deg = rec.values[1];
    rec.alt_m = rec.values[2];
    rec.roll_rad = rec.values[3];
    rec.pitch_rad = rec.values[4];
    rec.yaw_rad = rec.values[5];
    if (std::abs(rec.lat_deg) >= 90.0) t.failAt(0, "latitude outside (-90, 90) degrees");
    records.push_back(rec);
  }
  return records;
}

std::vector<OxtsRecord> readOxts(const std::filesystem::path& path) {
  return parseOxts(kitti_detail::readFileBytes(path), path.string());
}

std::vector<Eigen::Isometry3d> oxtsToImuPoses(const std::vector<OxtsRecord>& records) {
  std::vector<Eigen::Isometry3d> poses;
  if (records.empty()) return poses;
  const double scale = std::cos(records.front().lat_deg * kDegToRad);  // latToScale
  Eigen::Isometry3d T_0_inv = Eigen::Isometry3d::Identity();
  poses.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const OxtsRecord& r = records[i];
    // latlonToMercator
    const double mx = scale * r.lon_deg * kDegToRad * kEarthRadiusM;
    const double my = scale * kEarthRadiusM * std::log(std::tan((90.0 + r.lat_deg) * M_PI / 360.0));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(r.yaw_rad, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(r.pitch_rad, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(r.roll_rad, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(mx, my, r.alt_m);
    if (i == 0) T_0_inv = T.inverse();
    poses.push_back(T_0_inv * T);
  }
  return poses;
}

std::vector<Eigen::Isometry3d> oxtsToLidarPoses(const std::vector<OxtsRecord>& records,
                                                const KittiCalib& calib) {
  if (!hasImuToVelo(calib))
    throw std::invalid_argument("oxts poses need Tr_imu_velo, absent from the calibration");
  Eigen::Affine3d T_velo_imu = Eigen::Affine3d::Identity();
  T_velo_imu.matrix().topRows<3>() = calib.Tr_imu_velo;
  return posesOfMountedSensor(oxtsToImuPoses(records), T_velo_imu.inverse(Eigen::Affine));
}

}  // namespace slammot::eval
