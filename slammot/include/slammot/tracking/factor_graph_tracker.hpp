#pragma once
// Tracking-only mode of the factor-graph tracker (methods conf, conf-pred, fg3dmot): owns the
// Ceres problem of each frame, with the ego poses held constant (from ground truth, odometry or any
// pose stream), and runs association rounds, solve and track management.

#include <deque>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/tracking/object_window.hpp"
#include "slammot/tracking/track_management.hpp"
#include "slammot/tracking/tracker_config.hpp"
#include "slammot/tracking/tracker_timings.hpp"

namespace slammot {

/// Detections with a finite box and c_det >= min_detection_confidence (the low-score discard).
std::vector<Detection> filterDetections(const TrackerConfig& config,
                                        const std::vector<Detection>& detections);

/// The score a track's box is written with: the larger of the mean raw detector score over its
/// hits and the raw score of its last hit, less `drop_per_miss` for each consecutive miss. Raw
/// scores keep the detector's ranking (c_det, a sigmoid of PointRCNN's logits, saturates near 1);
/// the mean ranks a persistent false positive (many middling scores) below a true object, and the
/// max keeps a box that just became confident. A miss is evidence against the object (a coasted
/// box is where a lost track most often reports nothing real), so it lowers the score in the
/// score's own unit. The devkit's score sweep (sAMOTA) cuts whole tracks by their mean score.
double trackScore(const Track& track, double drop_per_miss);

/// Output record of a track (id, world box, velocity, c_pre, trackScore).
TrackOutput toTrackOutput(const Track& track, const TrackerConfig& config);

/// The track's window nodes before the current one, as revisions of the boxes output then
/// (collected only when the output is lagged: nothing else reads them).
void appendRevisions(const Track& track, std::vector<TrackRevision>& out);

/// Whether a confirmed track's output goes into the reported set: at most the class model's
/// max_reported_misses consecutive misses (predicted-only boxes beyond are not reported) and a
/// mean c_det of at least its report_min_mean_confidence.
bool isReported(const TrackerConfig& config, const TrackOutput& track);

class FactorGraphTracker {
 public:
  explicit FactorGraphTracker(const TrackerConfig& config);
  std::vector<TrackOutput> update(const std::vector<Detection>& detections_sensor,
                                  const Eigen::Isometry3d& T_world_ego, double stamp_s);
  const TrackerTimings& lastTimings() const { return timings_; }
  /// The last update's live tracks that it did not return (tentative, or confirmed and hidden by
  /// isReported): what a lagged output may still report (fixed_lag_output.hpp).
  const std::vector<TrackOutput>& lastUnreported() const { return unreported_; }
  /// Every live track's window estimates of its earlier frames (appendRevisions).
  const std::vector<TrackRevision>& lastRevisions() const { return revisions_; }
  const ObjectWindow& window() const { return window_; }

 private:
  TrackerConfig config_;
  ObjectWindow window_;
  TrackManager manager_;
  std::deque<EgoPoseBlock> ego_blocks_;  ///< One per window frame, oldest first.
  int frame_index_ = 0;
  TrackerTimings timings_;
  std::vector<TrackOutput> unreported_;
  std::vector<TrackRevision> revisions_;
};

}  // namespace slammot
