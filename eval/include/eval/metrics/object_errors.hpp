#pragma once
// Per-object errors (paper Table 4): for each GT object the track it was matched to most often;
// over the frames matched to that track, RMSE of the longitudinal and lateral position error in
// the object's heading frame and of the yaw error; and how many frames it was tracked.

#include <vector>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/mot_sequence.hpp"

namespace slammot::eval {

struct ObjectError {
  int gt_id = -1;
  int track_id = -1;       ///< Majority-matched track (-1: never matched).
  int gt_frames = 0;       ///< Frames the (non-ignored) object is present.
  int tracked_frames = 0;  ///< Frames matched to the majority track.
  double longitudinal_rmse_m = 0.0;
  double lateral_rmse_m = 0.0;
  double yaw_rmse_rad = 0.0;  ///< Yaw difference wrapped to [-pi, pi).
};

/// One frame's errors of a GT object against its majority track (what the RMSEs average).
struct ObjectErrorSample {
  int frame = 0;  ///< Position in the sequence.
  int gt_id = -1, track_id = -1;
  double longitudinal_m = 0.0, lateral_m = 0.0;  ///< Track - GT in the GT heading frame.
  double yaw_rad = 0.0;                          ///< Wrapped to [-pi, pi).
};

struct ObjectErrorSummary {
  std::vector<ObjectError> objects;        ///< Sorted by gt_id.
  std::vector<ObjectErrorSample> samples;  ///< By frame, then match order.
  /// Over all frames of all objects matched to their majority track.
  double longitudinal_rmse_m = 0.0, lateral_rmse_m = 0.0, yaw_rmse_rad = 0.0;
  double mean_tracked_frames = 0.0;  ///< Mean over the objects.
};

/// `matches` are the per-frame matches of `sequence` (e.g. from evaluateClearMot), by ids.
ObjectErrorSummary evaluateObjectErrors(const MotSequence& sequence,
                                        const SequenceMatches& matches);

}  // namespace slammot::eval
