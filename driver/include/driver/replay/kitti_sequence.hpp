#pragma once
// The inputs of one KITTI tracking sequence for the replay: frame count, calibration, detections
// per frame (LiDAR frame, calibrated c_det), ego poses (oxts, a pose file, or none) and scans.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "eval/kitti/detections_file.hpp"
#include "eval/kitti/kitti_types.hpp"
#include "eval/kitti/score_calibration.hpp"

namespace slammot::driver {

/// Which sensor the poses of a pose file describe.
enum class PoseFileFrame {
  kCamera,  ///< Rectified camera 0 (KITTI odometry convention, ORB-SLAM3): converted with
            ///< R_rect*Tr.
  kLidar,   ///< Already T_velo0_veloi.
};

/// Where the inputs live (the command line of `slammot kitti`).
struct KittiInputPaths {
  std::filesystem::path root;        ///< Holds calib/, label_02/ and optionally velodyne/, oxts/.
  std::filesystem::path detections;  ///< AB3DMOT layout or KITTI object-result layout.
  std::optional<std::filesystem::path> seqmap;     ///< Sequences to replay; else label_02's files.
  std::optional<std::filesystem::path> poses_dir;  ///< <dir>/<seq>.txt, KITTI odometry format.
  PoseFileFrame poses_frame = PoseFileFrame::kCamera;
  /// A seqmap whose frame ranges disagree with the labels: a warning instead of an error.
  bool allow_seqmap_mismatch = false;
};

struct SequenceSpec {
  std::string name;    ///< "0001"
  int num_frames = 0;  ///< Frames 0 .. num_frames-1.
};

struct KittiSequenceInput {
  SequenceSpec spec;
  eval::KittiCalib calib;
  eval::DetectionsPerFrame detections;         ///< Exactly spec.num_frames entries.
  std::vector<Eigen::Isometry3d> T_world_ego;  ///< One per frame; empty: no ego motion known.
  std::string ego_source;                      ///< "oxts", "poses (camera frame)", "none".
  std::vector<std::filesystem::path> scans;    ///< Every frame's scan, or empty when incomplete.
  int scans_found = 0;                         ///< velodyne/<seq>/*.bin present.
  /// velodyne_point_times/<seq>/<frame>.bin of every scan (point_times.hpp), or empty.
  std::vector<std::filesystem::path> point_times;
};

/// Sequences from the seqmap (its 4th column read as a last frame index or a frame count, decided
/// against the labels like the evaluator does) or from label_02/*.txt (frames = last label + 1).
/// Throws std::runtime_error naming a missing folder or file.
std::vector<SequenceSpec> listKittiSequences(const KittiInputPaths& paths);

/// Loads one sequence. Detections are read with `calibration`; the ego source is the pose file
/// when poses_dir is set, else oxts/<seq>.txt when present, else none. A pose or oxts file with
/// fewer records than frames is an error.
KittiSequenceInput loadKittiSequence(const KittiInputPaths& paths, const SequenceSpec& spec,
                                     const eval::ScoreCalibration& calibration);

}  // namespace slammot::driver
