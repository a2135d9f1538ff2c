#pragma once
// KITTI oxts GPS/IMU records (oxts/<seq>.txt, one 30-column line per frame) and the devkit's
// conversion to poses (convertOxtsToPose.m: Mercator projection scaled at the first latitude).

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "eval/kitti/kitti_types.hpp"

namespace slammot::eval {

struct OxtsRecord {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
  double roll_rad = 0.0;            ///< 0 = level, positive = left side up.
  double pitch_rad = 0.0;           ///< 0 = level, positive = front down.
  double yaw_rad = 0.0;             ///< 0 = east, positive = counter-clockwise.
  std::array<double, 30> values{};  ///< All 30 columns as read (velocities, rates, accuracies...).
};

/// Parses one 30-column record per non-blank line; empty text, cut lines, non-numbers throw
/// KittiParseError.
std::vector<OxtsRecord> parseOxts(std::string_view text, const std::string& source);
std::vector<OxtsRecord> readOxts(const std::filesystem::path& path);

/// Devkit conversion: t = Mercator(lat, lon) with scale cos(lat_0), z = altitude,
/// R = Rz(yaw) Ry(pitch) Rx(roll); every pose is expressed relative to the first:
/// T_imu0_imui = [R_0 t_0]^-1 [R_i t_i].
std::vector<Eigen::Isometry3d> oxtsToImuPoses(const std::vector<OxtsRecord>& records);

/// LiDAR ego poses T_velo0_veloi from the IMU poses and calib.Tr_imu_velo (= T_velo_imu);
/// throws std::invalid_argument when the calibration has no Tr_imu_velo.
std::vector<Eigen::Isometry3d> oxtsToLidarPoses(const std::vector<OxtsRecord>& records,
                                                const KittiCalib& calib);

}  // namespace slammot::eval
