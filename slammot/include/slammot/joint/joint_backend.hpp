#pragma once
// The tightly coupled SLAMMOT backend (paper Sec. III-E, Eq. 8-13): one Ceres problem per frame
// over a fixed lag of ego keyframe poses (odometry factors, gauge prior) and object states
// (perception factors with max-mixture association tied to the keyframe poses, CTRV motion and
// constant-velocity factors), solved jointly, so moving objects inform the ego estimate and the
// corrected ego poses inform tracking.
//
// Fed with odometry results (relative pose + covariance between keyframes, T_kf_ego for every
// frame), it never touches a scan: tests drive it with synthetic OdometryResults.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/joint/batch_history.hpp"
#include "slammot/joint/ego_keyframe_window.hpp"
#include "slammot/joint/joint_config.hpp"
#include "slammot/odometry/odometry_result.hpp"
#include "slammot/tracking/object_window.hpp"
#include "slammot/tracking/track_management.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

struct JointStepResult {
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();  ///< After the joint solve.
  bool solve_ok = true;        ///< False: a solve was rejected and the predicted state kept.
  bool odometry_valid = true;  ///< False: the odometry input was unusable (prediction used).
  bool is_keyframe = false;
  int keyframe_serial = -1;              ///< The keyframe this frame's detections were tied to.
  std::vector<TrackOutput> tracks;       ///< Confirmed tracks.
  std::vector<TrackOutput> tentative;    ///< Live tracks not yet confirmed (fixed_lag_output.hpp).
  std::vector<TrackRevision> revisions;  ///< Live tracks' window estimates of earlier frames.
  double association_ms = 0.0;
  double solve_ms = 0.0;
  int solve_rounds = 0;
  std::string solve_message;  ///< Why a solve was rejected (empty when solve_ok).
  /// On a keyframe that is due (JointConfig::covariance_every_n_keyframes): the solver's
  /// covariance of T_world_ego in the ego block's tangent (ego_covariance.hpp).
  std::optional<Matrix6d> ego_covariance;
};

class JointBackend {
 public:
  /// `tracker.method` must be a factor-graph method (conf, conf-pred, fg3dmot).
  JointBackend(const TrackerConfig& tracker, const JointConfig& joint);

  /// One frame: its odometry (OdometryResult fields used: stamp_s, T_world_ego, is_keyframe,
  /// keyframe_index, T_prevkf_kf, covariance_prevkf_kf, T_kf_ego) and its detections in the sensor
  /// frame. Stamps must increase (std::invalid_argument otherwise).
  JointStepResult step(const OdometryResult& odometry,
                       const std::vector<Detection>& detections_sensor, int frame_index);
  /// Tracking-only: the ego pose is given and held constant (ground truth, replayed poses).
  JointStepResult stepWithGivenPose(const Eigen::Isometry3d& T_world_ego,
                                    const std::vector<Detection>& detections_sensor,
                                    int frame_index, double stamp_s);

  /// Constant-velocity prediction of the ego pose at stamp_s from the last two outputs.
  Eigen::Isometry3d predictEgo(double stamp_s) const;

  /// Offline full-batch smoothing over everything seen: one pose per frame. Empty unless
  /// joint.keep_history_for_batch (the online pass keeps no history, so its memory stays flat).
  Trajectory smoothedTrajectory() const;

  const ObjectWindow& objects() const { return objects_; }
  const EgoKeyframeWindow& ego() const { return ego_; }
  const TrackerConfig& trackerConfig() const { return tracker_config_; }

 private:
  JointStepResult run(const EgoAnchor& anchor, const std::vector<Detection>& detections_sensor,
                      int frame_index, double stamp_s);
  /// Ties the frame's detections to its keyframe and opens the window frame (run's first step).
  void beginFrame(const EgoAnchor& anchor, const std::vector<Detection>& detections_sensor,
                  int frame_index, double stamp_s);
  /// The joint solve with its association rounds and fallbacks (run's second step).
  void solve(const EgoAnchor& anchor, JointStepResult& out);
  void checkStamp(double stamp_s) const;
  /// joint.decouple_ego_above_aspect_change_rad: re-binds the ego edges of the tracks whose
  /// aspect turned past it to the held ego copies (ego_trust.hpp), after the objects' factors.
  void holdEgoOfTurningAspects(ceres::Problem& problem);
  /// Whether that rule is on and some ego keyframe of the window can move.
  bool aspectRuleApplies() const;
  /// On a keyframe: the solved covariances of the newest and the next anchor keyframe, made
  /// marginal (EgoKeyframeWindow::marginalCovariance) and kept; the newest's is reported when due.
  /// `noise`: the odometry factors' calibrated noise (the sandwich of egoBlockCovariances).
  void updateCovariances(ceres::Problem& problem, const EgoAnchor& anchor,
                         const std::vector<ResidualNoise>& noise, JointStepResult& out);

  TrackerConfig tracker_config_;
  JointConfig config_;
  EgoKeyframeWindow ego_;
  ObjectWindow objects_;
  TrackManager manager_;
  std::vector<StampedPose> last_poses_;  ///< The last two online outputs (ego prediction).
  /// Per window frame (oldest first): its index and the sensor's place in its keyframe, T_kf_ego.
  std::deque<std::pair<int, Eigen::Vector3d>> sensor_in_keyframe_;
  std::unique_ptr<BatchHistory> history_;  ///< Only with keep_history_for_batch.
};

}  // namespace slammot
