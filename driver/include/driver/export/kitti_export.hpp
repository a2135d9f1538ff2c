#pragma once
// A simulated run written to disk in KITTI tracking layout (docs/cli.md: `slammot export`):
//   <out>/velodyne/<seq>/<frame %06d>.bin   float32 x y z reflectance, LiDAR frame
//   <out>/label_02/<seq>.txt                 17-column tracking labels, rectified camera frame
//   <out>/calib/<seq>.txt                    synthetic KITTI-like calibration, original spelling
//   <out>/poses/<seq>.txt                    camera-0 poses T_cam0_cami (KITTI odometry format)
//   <out>/sim_gt/<seq>.csv                   per object and frame: points, visible fraction, ...
//   <out>/detections/<Class>/<seq>.txt       the detector emulator's output, AB3DMOT layout
//   <out>/times/<seq>.txt                    frame stamps [s]
//   <out>/evaluate_tracking.seqmap           the sequence and its frame count
// Labels hold every object the scenario's evaluation scores in that frame (at least
// `min_points_on_object` LiDAR returns, within `max_range_m`); one the LiDAR hit but the
// evaluation ignores is a DontCare row (its image box only), as KITTI's annotators marked the
// objects too far from the scanner. Objects outside the camera image get truncated = 2 and a zero
// 2D box (camera evaluators ignore them).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "eval/kitti/kitti_types.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::driver {

struct ExportOptions {
  std::string scenario = "intersection-occlusion";  ///< Name in scenarios/ or a YAML path.
  std::filesystem::path out_dir;                    ///< Dataset root (created).
  std::string sequence = "0000";                    ///< Sequence name (4 digits in KITTI).
  int frames = 0;                                   ///< Stop after N frames (0: whole run).
  std::optional<std::uint64_t> seed;                ///< Overrides the scenario's seed.
  std::string profile;                              ///< Detector profile (empty: the scenario's).
  std::vector<std::string> detector_sets;           ///< `detector.KEY=VALUE` overrides (--set).
};

struct ExportSummary {
  int frames = 0;
  int label_rows = 0;
  int detections = 0;
};

/// A KITTI-like calibration: Tr_velo_cam = the axis permutation velodyne (x fwd, y left, z up)
/// -> camera (x right, y down, z fwd) with KITTI's ~0.27 m offset, R_rect = I, and the P2 of
/// KITTI tracking sequence 0000. Exactly orthonormal, so poses convert without loss.
eval::KittiCalib syntheticKittiCalib();

/// KITTI label type of a class (bus -> "Truck", two-wheelers -> "Cyclist", unknown -> "Misc").
std::string kittiTypeName(ObjectClass cls);

/// One label row of a ground-truth object seen from the LiDAR pose T_world_velo.
eval::KittiTrackingRow kittiLabelRow(const GroundTruthObject& object,
                                     const Eigen::Isometry3d& T_world_velo,
                                     const eval::KittiCalib& calib, int frame);

/// Runs the scenario through the simulator and writes the dataset; progress lines go to `log`.
ExportSummary exportKittiDataset(const ExportOptions& options, std::ostream& log);

}  // namespace slammot::driver
