#pragma once
// Tracking calibration files (calib/<seq>.txt), both spellings (docs/frames-and-conventions.md).

#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "eval/kitti/kitti_types.hpp"

namespace slammot::eval {

/// Parses a calibration text. Keys, with or without a trailing colon: P0..P3 (12 numbers; only P2
/// is kept), R_rect or R0_rect (9), Tr_velo_cam or Tr_velo_to_cam (12), Tr_imu_velo or
/// Tr_imu_to_velo (12, optional: left zero when absent). P2, R_rect and Tr_velo_cam are required.
/// Unknown or repeated keys, wrong counts, non-numbers and an empty text throw KittiParseError.
KittiCalib parseKittiCalib(std::string_view text, const std::string& source);
KittiCalib readKittiCalib(const std::filesystem::path& path);

/// Text in the original tracking spelling (`P2:`, `R_rect`, `Tr_velo_cam`, `Tr_imu_velo`, %.12e).
/// Only P2 is written among the projections (KittiCalib keeps no other).
std::string formatKittiCalib(const KittiCalib& calib);
void writeKittiCalib(const std::filesystem::path& path, const KittiCalib& calib);

/// T_rect_velo = R_rect * Tr_velo_cam (slammot::kittiRectFromVelo): LiDAR -> rectified camera 0.
Eigen::Affine3d rectFromVelo(const KittiCalib& calib);
/// True when Tr_imu_velo was given (not all zero).
bool hasImuToVelo(const KittiCalib& calib);

}  // namespace slammot::eval
