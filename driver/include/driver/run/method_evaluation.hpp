#pragma once
// Scores a recorded run: every method against the ground truth, in the sensor frame of each frame
// (as the KITTI devkit scores tracking: odometry drift does not count against the tracker), plus
// the ego trajectory from the known start. Also returns the per-frame matches behind the scores,
// which the ID timeline and the report show.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "driver/run/eval_settings.hpp"
#include "driver/run/method_scores.hpp"
#include "driver/run/run_record.hpp"
#include "eval/metrics/object_errors.hpp"

namespace slammot::driver {

/// Which GT objects the detector reported per frame (matched by BEV IoU in the sensor frame).
using DetectedIds = std::vector<std::vector<int>>;
/// (gt id, track id) pairs matched per frame by the CLEAR MOT assignment.
using FrameMatches = std::vector<std::vector<std::pair<int, int>>>;

struct MethodEvaluation {
  MethodScores scores;
  FrameMatches matches;
  std::vector<eval::ObjectError> object_errors;  ///< Per GT object (paper Table 4).
  /// Per matched frame (the report's plot).
  std::vector<eval::ObjectErrorSample> object_error_samples;
};

struct RunEvaluation {
  DetectedIds detected;                   ///< Shared by all methods.
  std::vector<MethodEvaluation> methods;  ///< Same order as RunRecord::methods.
};

/// T_gtworld_estworld from the known start: the estimate's first pose is put on the GT's first.
Eigen::Isometry3d knownStartAlignment(const RunRecord& run, const MethodRecord& method);

RunEvaluation evaluateRun(const RunRecord& run, const EvalSettings& settings);

}  // namespace slammot::driver
