#pragma once
// The SLAMMOT pipeline (paper Sec. III; docs/method.md): per Frame (points + detections, sensor
// frame), dynamic-point removal with the current tracks and the frame's detections, LiDAR odometry,
// then either the joint ego-object graph (conf, conf-pred, fg3dmot) or tracking on the odometry
// poses (separate, ab3dmot). Returns per frame the ego pose, the tracks and the stage timings.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/frame.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/odometry/odometry_result.hpp"
#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot {

struct StageTimings {
  double odometry_ms = 0.0;     ///< Dynamic-box prediction + registration.
  double association_ms = 0.0;  ///< Prediction, factor building, association, track management.
  double solve_ms = 0.0;        ///< Ceres solves.
  double core_ms = 0.0;         ///< The whole process() call.
};

struct SlamMotFrameResult {
  int frame_index = 0;
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();  ///< The pipeline's world frame.
  bool odometry_converged = false;  ///< True as well when the pose was given.
  bool solve_ok = true;             ///< False: the joint solve was rejected this frame.
  bool is_keyframe = false;
  std::vector<TrackOutput> tracks;  ///< Reported tracks (ClassModel::max_reported_misses).
  /// Live tracks not reported this frame (tentative, or hidden by the report rule): a lagged
  /// output (fixed_lag_output.hpp) reports them when their track is reported soon after.
  std::vector<TrackOutput> unreported;
  std::vector<TrackRevision> revisions;  ///< Window estimates of earlier frames' boxes.
  StageTimings timings;
  /// Solver covariance of T_world_ego on due keyframes (joint.covariance_every_n_keyframes;
  /// odometry alone for separate/ab3dmot), in the ego block's tangent (ego_covariance.hpp).
  std::optional<Matrix6d> ego_covariance;
};

class SlamMot {
 public:
  /// Throws std::invalid_argument on an invalid odometry/joint configuration.
  explicit SlamMot(SlamMotConfig config);
  ~SlamMot();
  SlamMot(SlamMot&&) noexcept;
  SlamMot& operator=(SlamMot&&) noexcept;

  /// One frame; stamps must increase (std::invalid_argument otherwise). With
  /// `T_world_ego_override` the scan is not registered and the given pose is used (held constant
  /// in the joint graph): tracking-only replay, e.g. KITTI without scans. Empty scans and frames
  /// without detections still give a result.
  SlamMotFrameResult process(const Frame& frame,
                             const Eigen::Isometry3d* T_world_ego_override = nullptr);

  /// Offline full-batch smoothed ego poses, one per frame: joint methods with
  /// joint.keep_history_for_batch only (empty otherwise).
  std::vector<StampedPose> smoothedTrajectory() const;

  /// The odometry result of the last registered frame (nothing before the first).
  const std::optional<OdometryResult>& lastOdometry() const;
  /// The odometry's accumulated static map (keyframe points, world frame of this pipeline).
  const std::vector<Eigen::Vector3f>& staticMapPoints() const;
  const SlamMotConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slammot
