#pragma once
// `slammot kitti` (docs/cli.md): replay a KITTI tracking root, write per-method result folders,
// results.json and report.html, and print the evaluation table.

#include <ostream>
#include <string>
#include <vector>

namespace slammot::driver {

struct KittiCommandOptions {
  std::string root;        ///< KITTI tracking root (calib/, label_02/, [velodyne/, oxts/]).
  std::string detections;  ///< Detector folder (AB3DMOT or KITTI object-result layout);
                           ///< empty: <root>/detections (an export's), else an error.
  std::string seqmap;  ///< Empty: <root>/evaluate_tracking.seqmap, else every label_02 sequence.
  std::string poses;   ///< Pose folder (<seq>.txt, KITTI odometry format); empty: none.
  std::string poses_frame = "camera";  ///< camera | lidar: which sensor the pose files describe.
  std::string methods = "all";         ///< all | name | comma list.
  std::string out;                     ///< Empty: runs/kitti-<time>/.
  std::string score_calibration = "auto";  ///< auto | identity | sigmoid[:s:o] | linear:s:o.
  std::string mode = "auto";               ///< auto | full | tracking.
  std::vector<double> iou_thresholds = {0.25, 0.5};
  bool sweep = true;                   ///< sAMOTA / best-threshold MOTA sweep.
  bool quiet = false;                  ///< No progress bar.
  bool allow_seqmap_mismatch = false;  ///< Seqmap/label disagreement: warning, not error.
  bool force = false;                  ///< Clear a non-empty run folder first (run_folder.hpp).
  bool report = true;                  ///< report.html (scripts/report.py --kitti).
  /// tracker.KEY=VALUE, odometry.KEY=VALUE or joint.KEY=VALUE (core_settings.hpp).
  std::vector<std::string> sets;
};

/// Runs the command; returns the exit code (errors are printed to `err`, naming file/line).
int kittiCommand(const KittiCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace slammot::driver
