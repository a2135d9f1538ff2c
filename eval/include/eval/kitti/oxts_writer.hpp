#pragma once
// Writes KITTI oxts records (oxts/<seq>.txt) from known poses: the inverse of the devkit's
// convertOxtsToPose.m that oxts.hpp implements, so the devkit and third-party tools read an
// exported ego trajectory as they read a real drive's GPS/IMU.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "eval/kitti/kitti_types.hpp"
#include "eval/kitti/oxts.hpp"

namespace slammot::eval {

/// Where the first pose is put on the globe (default: Karlsruhe, where KITTI drove).
struct OxtsOrigin {
  double lat_deg = 49.011;
  double lon_deg = 8.4236;
  double alt_m = 112.0;
};

/// Records of IMU poses T_world_imu in a local east-north-up world (x east, y north, z up, the
/// SUMO network's frame): the first pose's position goes to `origin`, every later one keeps its
/// offset from it in the devkit's Mercator plane (scale cos(origin.lat)); roll/pitch/yaw are the
/// world rotation R = Rz(yaw) Ry(pitch) Rx(roll), so oxtsToImuPoses gives back
/// T_world_imu0^-1 T_world_imui. Velocities, accelerations (with gravity, as an accelerometer
/// reads) and angular rates are central differences over `stamps_s`; accuracies 0.01 m and
/// 0.01 m/s (the simulator's poses are exact), status columns 4 10 4 4 0. Throws
/// std::invalid_argument when the sizes differ or a stamp does not increase.
std::vector<OxtsRecord> imuPosesToOxts(const std::vector<Eigen::Isometry3d>& T_world_imu,
                                       const std::vector<double>& stamps_s,
                                       const OxtsOrigin& origin = {});

/// The same from LiDAR poses T_world_velo and the calibration's Tr_imu_velo (= T_velo_imu).
std::vector<OxtsRecord> lidarPosesToOxts(const std::vector<Eigen::Isometry3d>& T_world_velo,
                                         const std::vector<double>& stamps_s,
                                         const KittiCalib& calib, const OxtsOrigin& origin = {});

/// One 30-column line per record, KITTI's column order: lat/lon %.12f deg (1e-12 deg is 1e-7 m),
/// alt %.6f m, angles %.12f rad, the rest %.6f, the five status fields as integers.
std::string formatOxts(const std::vector<OxtsRecord>& records);
void writeOxts(const std::filesystem::path& file, const std::vector<OxtsRecord>& records);

}  // namespace slammot::eval
