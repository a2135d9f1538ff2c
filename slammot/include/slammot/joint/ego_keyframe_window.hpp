#pragma once
// The ego half of the joint graph (Sec. III-E, Eq. 9 and 13): keyframe poses X_E,k* as double[7]
// blocks (ego_pose_block.hpp), odometry factors between consecutive keyframes, the gauge prior on
// the first keyframe, and a fixed lag: only the last `window_keyframes` keyframes are states. By
// default the oldest of them is held constant (older states are fixed at their last estimate);
// with marginalize_ego_keyframes a keyframe leaving the window is marginalised instead
// (marginalization.hpp): its prior and odometry factor become a Gaussian prior on the new oldest
// keyframe, which stays a state.
//
// Every frame is tied to a keyframe block: a keyframe to its own, a non-keyframe to the latest
// keyframe through the odometry's relative pose T_kf_ego (asynchronous estimation), so its
// detections become virtual measurements in that keyframe.

#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include <ceres/problem.h>
#include <Eigen/Geometry>

#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/marginal_prior_factor.hpp"
#include "slammot/joint/joint_config.hpp"
#include "slammot/odometry/odometry_result.hpp"
#include "slammot/tracking/object_window.hpp"

namespace slammot {

/// An odometry factor's covariance with the per-axis floors of `config` added to its diagonal
/// (the factor's error is in the later keyframe's frame: x forward, z up), then each axis' sigma
/// capped at the ceilings (max_odometry_sigma_*).
Matrix6d flooredOdometryCovariance(const Matrix6d& covariance, const JointConfig& config);

/// A residual block whose whitened residual has covariance S instead of I.
struct ResidualNoise {
  ceres::ResidualBlockId residual = nullptr;
  Matrix6d S = Matrix6d::Identity();
};

struct EgoKeyframe {
  EgoPoseBlock pose{};  ///< Estimated T_world_kf (the joint graph's world).
  Eigen::Isometry3d T_odom_kf = Eigen::Isometry3d::Identity();  ///< The odometry's own pose of it.
  int odometry_keyframe = -1;  ///< OdometryResult::keyframe_index; -1: given pose.
  int serial = 0;              ///< 0, 1, 2, ... in order of creation.
  int frame_index = 0;
  double stamp_s = 0.0;
  bool given = false;      ///< Pose given from outside (tracking-only replay): always constant.
  bool has_prior = false;  ///< First keyframe: carries the gauge prior.
  /// Odometry factor from the previous keyframe of the deque (when there is one).
  bool has_odometry = false;
  Eigen::Isometry3d T_prevkf_kf = Eigen::Isometry3d::Identity();
  Matrix6d sqrt_information = Matrix6d::Identity();
  /// The step's covariance under the odometry's calibrated model (NaN: none, the weight is true).
  Matrix6d calibrated_covariance = Matrix6d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The keyframe scan's s^2 H^-1 against the map (OdometryResult::registration_covariance).
  Matrix6d scan_covariance = Matrix6d::Zero();
  /// Constant copy of `pose` for factors that must not move the ego (EgoDecoupling).
  EgoPoseBlock held_copy{};
  /// Marginal covariance of `pose` (block tangent) from its latest covariance solve, if any.
  std::optional<Matrix6d> covariance;
};

/// Where a frame's detections live: the keyframe block and the frame relative to it.
struct EgoAnchor {
  double* block = nullptr;
  int keyframe_serial = -1;
  Eigen::Isometry3d T_kf_ego = Eigen::Isometry3d::Identity();
  bool new_keyframe = false;
  bool odometry_valid = true;  ///< False: the input was unusable and a prediction was used.
};

class EgoKeyframeWindow {
 public:
  /// `calibrated_weights`: the odometry factors are weighted by the odometry's calibrated
  /// covariance alone (no floors): the odometry-only chain of the reported covariance.
  EgoKeyframeWindow(const JointConfig& config, int min_keyframes, bool calibrated_weights = false);

  /// Adds the frame of an odometry result. `T_world_ego_predicted` (this graph's world) is used
  /// when the result is unusable (non-finite pose) or comes before the odometry's first keyframe.
  EgoAnchor addOdometry(const OdometryResult& odometry, int frame_index,
                        const Eigen::Isometry3d& T_world_ego_predicted);
  /// Adds a frame whose pose is given (held constant): a keyframe of its own.
  EgoAnchor addGivenPose(const Eigen::Isometry3d& T_world_ego, int frame_index, double stamp_s);

  /// Adds every keyframe block (with its manifold), the odometry factors and the prior. The oldest
  /// keyframe is constant unless it carries the prior; given poses are always constant.
  /// `hold_all`: every keyframe constant (objects-only fallback solve).
  /// `held_copies`: also adds each keyframe's held_copy, set to its pose, as a constant block.
  /// `noise`: when given, receives each odometry factor with S = L Q L^T, the covariance of its
  /// whitened residual under the reported model (L its sqrt information, Q the model's drift
  /// increment, ego_covariance_model.hpp), and the gauge prior with S = 0, for the sandwich
  /// covariance (ego_covariance.hpp).
  void addToProblem(ceres::Problem& problem, bool hold_all = false, bool held_copies = false,
                    std::vector<ResidualNoise>* noise = nullptr);
  /// The held copy of a keyframe's pose block (nullptr when `block` is no keyframe of the window).
  double* heldCopy(const double* block);
  /// Drops the oldest keyframes beyond the window that no frame of `frames` refers to; appends
  /// them to `dropped` when given (history for the batch pass).
  void prune(const std::deque<WindowFrame>& frames, std::vector<EgoKeyframe>* dropped = nullptr);

  const std::deque<EgoKeyframe>& keyframes() const { return keyframes_; }
  bool empty() const { return keyframes_.empty(); }
  const EgoKeyframe& latest() const { return keyframes_.back(); }
  /// The marginal covariance of a free keyframe from the one the solve gives, which is conditional
  /// on the held anchor (the oldest keyframe, fixed at its estimate):
  ///   P = P_cond + A P_anchor A^T,  A = [I  -2 [t_kf - t_anchor]x ; 0  I].
  /// Every world-frame state of the window (ego and objects) was placed through the ego chain up
  /// to the anchor, so the anchor's error is, to first order, a rigid world-frame error shared by
  /// the whole window; A carries such an error (translation rho, left rotation phi) from the
  /// anchor's tangent to the keyframe's: e_kf = e_anchor + (phi x (t_kf - t_anchor), 0), with
  /// phi = 2 delta (the tangent's rotation is Ceres' quaternion delta, half the angle).
  /// P_anchor is 0 when the oldest keyframe is free (gauge prior or marginal prior in the graph).
  Matrix6d marginalCovariance(const double* block, const Matrix6d& conditional) const;
  /// A P_anchor A^T of marginalCovariance for a given P_anchor (0 when the oldest is free).
  Matrix6d anchorTerm(const double* block, const Matrix6d& anchor_covariance) const;
  /// Records the marginal covariance of a keyframe of the window (no-op for other blocks).
  void setCovariance(const double* block, const Matrix6d& marginal);
  /// The marginal prior on the oldest keyframe (marginalize_ego_keyframes), if any.
  const std::optional<MarginalPrior>& marginalPrior() const { return marginal_prior_; }

 private:
  EgoAnchor pushKeyframe(EgoKeyframe kf, const Eigen::Isometry3d& T_world_kf);
  /// addOdometry for an unusable odometry pose: the frame is placed by the prediction.
  EgoAnchor addPredicted(EgoKeyframe kf, const Eigen::Isometry3d& T_world_ego_predicted);
  Matrix6d sqrtInformation(const Matrix6d& covariance) const;
  Matrix6d fallbackSqrtInformation() const;
  Matrix6d calibratedSqrtInformation(const Matrix6d& covariance) const;
  /// Folds the oldest keyframe's prior and its odometry factor into marginal_prior_ on the next.
  void marginalizeFront();
  /// The oldest keyframe carries no prior and is held constant (the fixed-lag anchor).
  bool frontHeld() const;

  JointConfig config_;
  int max_keyframes_;
  bool calibrated_weights_ = false;
  std::deque<EgoKeyframe> keyframes_;  ///< Oldest first; references stay valid across push/pop.
  std::optional<MarginalPrior> marginal_prior_;  ///< On keyframes_.front() only.
  bool prior_used_ = false;
  int next_serial_ = 0;
};

}  // namespace slammot
