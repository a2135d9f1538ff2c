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
    // The fields that make the pose go through the shared plausibility table (oxtsToImuPoses
    // would turn a 1e300 altitude or a 90 deg latitude into an absurd or infinite pose).
    using plausibility::Quantity;
    rec.lat_deg = t.plausible(0, Quantity::kLatitude, "lat");
    rec.lon_deg = t.plausible(1, Quantity::kLongitude, "lon");
    rec.alt_m = t.plausible(2, Quantity::kAltitude, "alt");
    rec.roll_rad = t.plausible(3, Quantity::kAngle, "roll");
    rec.pitch_rad = t.plausible(4, Quantity::kAngle, "pitch");
    rec.yaw_rad = t.plausible(5, Quantity::kAngle, "yaw");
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
