#pragma once
// Pose files in KITTI odometry format: one 3x4 row-major [R|t] per line, T_frame0_framei.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/trajectory.hpp"

namespace slammot::eval {

/// Parses one pose per non-blank line (12 numbers). A rotation further than 1e-3 (max entry of
/// R^T R - I) from orthonormal is an error; accepted rotations are re-orthonormalised (the files
/// print 6-9 digits). Translations and steps between poses must pass the plausibility table
/// (plausibility.hpp). An empty text, a cut line or a non-number throws KittiParseError.
std::vector<Eigen::Isometry3d> parseKittiPoses(std::string_view text, const std::string& source);
std::vector<Eigen::Isometry3d> readKittiPoses(const std::filesystem::path& path);
/// One line per pose, 12 numbers in %.9e.
std::string formatKittiPoses(const std::vector<Eigen::Isometry3d>& poses);
void writeKittiPoses(const std::filesystem::path& path,
                     const std::vector<Eigen::Isometry3d>& poses);

/// Nearest isometry to an affine transform (rotation by SVD projection, translation kept).
Eigen::Isometry3d nearestIsometry(const Eigen::Affine3d& T);

/// Poses of sensor a given poses of sensor b rigidly mounted with extrinsic T_b_a (maps a points
/// into b): T_a0_ai = T_b_a^-1 * T_b0_bi * T_b_a. Camera-0 poses to LiDAR poses: pass
/// T_b_a = T_cam_velo (Tr, or R_rect*Tr for rectified-camera poses): T_velo = Tr^-1 T_cam Tr.
std::vector<Eigen::Isometry3d> posesOfMountedSensor(const std::vector<Eigen::Isometry3d>& T_b0_bi,
                                                    const Eigen::Affine3d& T_b_a);

/// Stamped trajectory with stamp_s = i * frame_period_s (KITTI sweeps are 10 Hz).
Trajectory toTrajectory(const std::vector<Eigen::Isometry3d>& poses, double frame_period_s = 0.1);

}  // namespace slammot::eval
