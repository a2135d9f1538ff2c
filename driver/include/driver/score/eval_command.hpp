#pragma once
// `slammot eval --gt DIR --results DIR ...`: scores any KITTI-format tracking results the way
// AB3DMOT's 3D devkit and TrackEval do (docs/metrics.md, docs/cli.md), one report per class.

#include <ostream>
#include <string>

namespace slammot::driver {

struct EvalCommandOptions {
  std::string gt;                      ///< KITTI root holding label_02/, or the label_02 folder.
  std::string results;                 ///< Folder with <seq>.txt (or data/<seq>.txt).
  std::string seqmap;                  ///< Seqmap file; empty: every label file.
  std::string seqmap_layout = "auto";  ///< auto | last-index | count.
  std::string cls = "car";             ///< car | pedestrian | cyclist | all.
  std::string similarity = "iou3d";    ///< iou3d | bev | center.
  std::string out;                     ///< eval.json, eval_<class>.csv, report.html; empty: none.
  double iou = 0.25;
  double max_center_distance_m = 2.0;
  bool sweep = false;
  bool no_hota = false;
  bool allow_seqmap_mismatch = false;
  bool report = true;
};

/// Prints one table per class to `out` and, with --out, writes the files into a run folder
/// (marked complete at the end). Returns the exit code (0); input errors throw.
int evalCommand(const EvalCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace slammot::driver
