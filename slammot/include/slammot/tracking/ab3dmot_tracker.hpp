#pragma once
// AB3DMOT baseline (Weng et al., "3D Multi-Object Tracking: A Baseline and New Evaluation
// Metrics", IROS 2020): a 10-state constant-velocity Kalman filter (x, y, z, yaw, l, w, h, vx, vy,
// vz; velocities per frame), Hungarian assignment on 3D IoU with IoU >= iou_threshold, the
// orientation correction of its update step, and its birth/death rules (report when
// hits >= min_hits or within the first min_hits frames; delete after max_age frames unmatched).
// Here it runs in the world frame (detections moved with T_world_ego), the same input the other
// methods get.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

class Ab3dmotTracker {
 public:
  explicit Ab3dmotTracker(const TrackerConfig& config);
  std::vector<TrackOutput> update(const std::vector<Detection>& detections_sensor,
                                  const Eigen::Isometry3d& T_world_ego, double stamp_s);
  double lastAssociationMs() const { return association_ms_; }
  /// The last update's live tracks short of min_hits, which it did not return.
  const std::vector<TrackOutput>& lastUnreported() const { return unreported_; }

 private:
  using State = Eigen::Matrix<double, 10, 1>;
  using Cov = Eigen::Matrix<double, 10, 10>;
  struct KalmanTrack {
    int id = -1;
    ObjectClass cls = ObjectClass::kCar;
    State x = State::Zero();
    Cov P = Cov::Identity();
    int hits = 1;
    int time_since_update = 0;
    int age = 0;
    double score = 0.0;      ///< c_det of the last associated detection.
    double raw_score = 0.0;  ///< Its raw detector score: the KITTI result score, as AB3DMOT writes.
    double confidence_sum = 0.0;  ///< c_det summed over the hits (TrackOutput::mean_confidence).
  };

  /// The live tracks' outputs: the reported ones returned, the others kept in unreported_.
  std::vector<TrackOutput> collectOutputs(double dt);
  void predict(KalmanTrack& t) const;
  void correct(KalmanTrack& t, const Box3& box_world) const;
  static TrackOutput outputOf(const KalmanTrack& t, double dt);
  static Box3 boxOf(const State& x);

  TrackerConfig config_;
  std::vector<KalmanTrack> tracks_;
  int frame_count_ = 0;
  int next_id_ = 1;
  double last_stamp_s_ = 0.0;
  double association_ms_ = 0.0;
  std::vector<TrackOutput> unreported_;
};

}  // namespace slammot
