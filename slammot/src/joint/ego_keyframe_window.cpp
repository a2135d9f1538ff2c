#include "slammot/joint/ego_keyframe_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "slammot/core/se3.hpp"
#include "slammot/factors/ego_pose_prior_factor.hpp"
#include "slammot/factors/odometry_factor.hpp"
#include "slammot/factors/pose_error.hpp"
#include "slammot/joint/ego_covariance_model.hpp"
#include "slammot/joint/marginalization.hpp"

namespace slammot {

EgoKeyframeWindow::EgoKeyframeWindow(const JointConfig& config, int min_keyframes,
                                     bool calibrated_weights)
    : config_(config),
      max_keyframes_(std::max({config.window_keyframes, min_keyframes, 2})),
      calibrated_weights_(calibrated_weights) {}

Matrix6d flooredOdometryCovariance(const Matrix6d& covariance, const JointConfig& c) {
  const double sigma[6] = {c.min_odometry_sigma_forward_m,  c.min_odometry_sigma_lateral_m,
                           c.min_odometry_sigma_vertical_m, c.min_odometry_sigma_roll_rad,
                           c.min_odometry_sigma_pitch_rad,  c.min_odometry_sigma_yaw_rad};
  Matrix6d floored = covariance;
  for (int i = 0; i < 6; ++i) floored(i, i) += sigma[i] * sigma[i];
  // The ceiling scales an axis' row and column (D C D keeps the correlations and positive
  // definiteness), so object evidence can only nudge a keyframe step the odometry doubts.
  const double cap[2] = {c.max_odometry_sigma_translation_m, c.max_odometry_sigma_rotation_rad};
  Eigen::Matrix<double, 6, 1> scale = Eigen::Matrix<double, 6, 1>::Ones();
  for (int i = 0; i < 6; ++i) {
    const double cap_i = cap[i / 3];
    const double sigma_i = std::sqrt(floored(i, i));
    if (cap_i > 0.0 && sigma_i > cap_i) scale[i] = cap_i / sigma_i;
  }
  return scale.asDiagonal() * floored * scale.asDiagonal();
}

Matrix6d EgoKeyframeWindow::sqrtInformation(const Matrix6d& covariance) const {
  return poseSqrtInformation(flooredOdometryCovariance(covariance, config_), 0.0, 0.0,
                             config_.fallback_odometry_sigma_translation_m,
                             config_.fallback_odometry_sigma_rotation_rad);
}

Matrix6d EgoKeyframeWindow::calibratedSqrtInformation(const Matrix6d& covariance) const {
  return poseSqrtInformation(covariance, 0.0, 0.0, config_.fallback_odometry_sigma_translation_m,
                             config_.fallback_odometry_sigma_rotation_rad);
}

Matrix6d EgoKeyframeWindow::fallbackSqrtInformation() const {
  Matrix6d nan_cov = Matrix6d::Constant(std::numeric_limits<double>::quiet_NaN());
  return sqrtInformation(nan_cov);
}

EgoAnchor EgoKeyframeWindow::pushKeyframe(EgoKeyframe kf, const Eigen::Isometry3d& T_world_kf) {
  kf.pose = toEgoPoseBlock(T_world_kf);
  kf.serial = next_serial_++;
  keyframes_.push_back(std::move(kf));
  EgoAnchor a;
  a.block = keyframes_.back().pose.data();
  a.keyframe_serial = keyframes_.back().serial;
  a.new_keyframe = true;
  return a;
}

EgoAnchor EgoKeyframeWindow::addPredicted(EgoKeyframe kf,
                                          const Eigen::Isometry3d& T_world_ego_predicted) {
  // Unusable odometry: the frame is placed by the prediction, relative to the latest keyframe.
  EgoAnchor a;
  a.odometry_valid = false;
  if (keyframes_.empty()) {
    kf.given = true;
    kf.T_odom_kf = T_world_ego_predicted;
    a = pushKeyframe(std::move(kf), T_world_ego_predicted);
    a.odometry_valid = false;
    return a;
  }
  a.block = keyframes_.back().pose.data();
  a.keyframe_serial = keyframes_.back().serial;
  a.T_kf_ego = fromEgoPoseBlock(a.block).inverse() * T_world_ego_predicted;
  return a;
}

EgoAnchor EgoKeyframeWindow::addOdometry(const OdometryResult& odo, int frame_index,
                                         const Eigen::Isometry3d& T_world_ego_predicted) {
  EgoKeyframe kf;
  kf.frame_index = frame_index;
  kf.stamp_s = odo.stamp_s;
  if (!isValidPose(odo.T_world_ego)) return addPredicted(std::move(kf), T_world_ego_predicted);
  if (odo.keyframe_index < 0) {
    // Before the odometry's first keyframe (no registered scan yet): a constant stand-in block at
    // the odometry's pose, which is still this graph's world (the prior is not placed yet).
    kf.given = true;
    kf.T_odom_kf = odo.T_world_ego;
    return pushKeyframe(std::move(kf), prior_used_ ? T_world_ego_predicted : odo.T_world_ego);
  }
  const bool chained = !keyframes_.empty() && keyframes_.back().odometry_keyframe ==
                                                  odo.keyframe_index - (odo.is_keyframe ? 1 : 0);
  if (odo.is_keyframe) {
    kf.odometry_keyframe = odo.keyframe_index;
    kf.T_odom_kf = odo.T_world_ego;
    kf.scan_covariance = odo.registration_covariance;
    if (!prior_used_) {  // Eq. 13's e_p: the world is the odometry's world at its first keyframe
      prior_used_ = true;
      kf.has_prior = true;
      return pushKeyframe(std::move(kf), odo.T_world_ego);
    }
    const EgoKeyframe& prev = keyframes_.back();
    kf.has_odometry = true;
    if (chained && isValidPose(odo.T_prevkf_kf)) {
      kf.T_prevkf_kf = odo.T_prevkf_kf;
      kf.calibrated_covariance = odo.calibrated_covariance_prevkf_kf;
      kf.sqrt_information = calibrated_weights_
                                ? calibratedSqrtInformation(kf.calibrated_covariance)
                                : sqrtInformation(odo.covariance_prevkf_kf);
    } else {  // chain broken: relative pose from the odometry's absolute poses, loosely weighted
      kf.T_prevkf_kf = prev.T_odom_kf.inverse() * odo.T_world_ego;
      kf.sqrt_information = fallbackSqrtInformation();
    }
    // Initialised from the latest estimate, so earlier corrections carry forward (Eq. 9).
    const Eigen::Isometry3d T_world_kf = fromEgoPoseBlock(prev.pose.data()) * kf.T_prevkf_kf;
    return pushKeyframe(std::move(kf), T_world_kf);
  }
  // Non-keyframe: a virtual measurement in the latest keyframe via T_kf_ego (Sec. III-E).
  EgoAnchor a;
  if (keyframes_.empty()) {
    kf.given = true;
    kf.T_odom_kf = odo.T_world_ego;
    return pushKeyframe(std::move(kf), odo.T_world_ego);
  }
  const EgoKeyframe& latest = keyframes_.back();
  a.block = keyframes_.back().pose.data();
  a.keyframe_serial = latest.serial;
  a.T_kf_ego = chained && isValidPose(odo.T_kf_ego) ? odo.T_kf_ego
                                                    : latest.T_odom_kf.inverse() * odo.T_world_ego;
  return a;
}

EgoAnchor EgoKeyframeWindow::addGivenPose(const Eigen::Isometry3d& T_world_ego, int frame_index,
                                          double stamp_s) {
  EgoKeyframe kf;
  kf.frame_index = frame_index;
  kf.stamp_s = stamp_s;
  kf.given = true;
  kf.T_odom_kf = T_world_ego;
  return pushKeyframe(std::move(kf), T_world_ego);
}

bool EgoKeyframeWindow::frontHeld() const {
  return !keyframes_.empty() && !keyframes_.front().has_prior && !marginal_prior_.has_value();
}

double* EgoKeyframeWindow::heldCopy(const double* block) {
  for (EgoKeyframe& kf : keyframes_) {
    if (kf.pose.data() == block) return kf.held_copy.data();
  }
  return nullptr;
}

Matrix6d EgoKeyframeWindow::marginalCovariance(const double* block,
                                               const Matrix6d& conditional) const {
  if (!frontHeld() || !keyframes_.front().covariance) return conditional;
  return conditional + anchorTerm(block, *keyframes_.front().covariance);
}

Matrix6d EgoKeyframeWindow::anchorTerm(const double* block,
                                       const Matrix6d& anchor_covariance) const {
  if (!frontHeld()) return Matrix6d::Zero();
  const EgoKeyframe& anchor = keyframes_.front();
  const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(block) -
                            Eigen::Map<const Eigen::Vector3d>(anchor.pose.data());
  // The tangent's rotation part is Ceres' quaternion delta, half the rotation vector: phi = 2
  // delta.
  Matrix6d A = Matrix6d::Identity();
  A.topRightCorner<3, 3>() << 0.0, d.z(), -d.y(), -d.z(), 0.0, d.x(), d.y(), -d.x(), 0.0;
  A.topRightCorner<3, 3>() *= 2.0;
  return A * anchor_covariance * A.transpose();
}

void EgoKeyframeWindow::setCovariance(const double* block, const Matrix6d& marginal) {
  for (EgoKeyframe& kf : keyframes_) {
    if (kf.pose.data() == block) kf.covariance = marginal;
  }
}

void EgoKeyframeWindow::addToProblem(ceres::Problem& problem, bool hold_all, bool held_copies,
                                     std::vector<ResidualNoise>* noise) {
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    EgoKeyframe& kf = keyframes_[i];
    problem.AddParameterBlock(kf.pose.data(), kEgoPoseSize, makeEgoPoseManifold().release());
    if (hold_all || kf.given || (i == 0 && frontHeld())) {  // fixed lag: the oldest is held
      problem.SetParameterBlockConstant(kf.pose.data());
    }
    if (held_copies) {
      kf.held_copy = kf.pose;
      problem.AddParameterBlock(kf.held_copy.data(), kEgoPoseSize);
      problem.SetParameterBlockConstant(kf.held_copy.data());
    }
    if (kf.has_prior) {
      const ceres::ResidualBlockId id = problem.AddResidualBlock(
          EgoPosePriorFactor::Create(kf.T_odom_kf, config_.prior_sigma_translation_m,
                                     config_.prior_sigma_rotation_rad),
          nullptr, kf.pose.data());  // Eq. 13, e_p
      // The reported error is taken after the known-start alignment, which puts the first pose on
      // the ground truth: the gauge prior's own uncertainty is not in it (S = 0).
      if (noise != nullptr && !calibrated_weights_) noise->push_back({id, Matrix6d::Zero()});
    }
    if (kf.has_odometry && i > 0) {
      const ceres::ResidualBlockId id = problem.AddResidualBlock(
          OdometryFactor::Create(kf.T_prevkf_kf, kf.sqrt_information), nullptr,
          keyframes_[i - 1].pose.data(), kf.pose.data());  // Eq. 9
      if (noise != nullptr && !calibrated_weights_ && kf.calibrated_covariance.allFinite()) {
        const Matrix6d& L = kf.sqrt_information;
        const Matrix6d Q = driftIncrement(config_, kf.T_prevkf_kf, kf.calibrated_covariance);
        noise->push_back({id, L * Q * L.transpose()});
      }
    }
  }
  if (marginal_prior_) {
    auto* f = MarginalPriorFactor::Create(*marginal_prior_);
    const ceres::ResidualBlockId id = problem.AddResidualBlock(f, nullptr, f->parameterBlocks());
    // What the marginalised keyframes' factors said, at their own noise (not the objects' scale).
    if (noise != nullptr && !calibrated_weights_ && f->num_residuals() == 6)
      noise->push_back({id, Matrix6d::Identity()});
  }
}

void EgoKeyframeWindow::marginalizeFront() {
  const EgoKeyframe& front = keyframes_[0];
  const EgoKeyframe& next = keyframes_[1];
  std::vector<std::unique_ptr<ceres::CostFunction>> owned;
  std::vector<MarginalFactor> factors;
  auto add = [&](ceres::CostFunction* f, std::vector<double*> blocks) {
    owned.emplace_back(f);
    factors.push_back({f, std::move(blocks)});
  };
  double* x_front = keyframes_[0].pose.data();
  double* x_next = keyframes_[1].pose.data();
  if (front.has_prior) {
    add(EgoPosePriorFactor::Create(front.T_odom_kf, config_.prior_sigma_translation_m,
                                   config_.prior_sigma_rotation_rad),
        {x_front});
  }
  if (marginal_prior_) {
    auto* f = MarginalPriorFactor::Create(*marginal_prior_);
    add(f, f->parameterBlocks());
  }
  if (next.has_odometry)
    add(OdometryFactor::Create(next.T_prevkf_kf, next.sqrt_information), {x_front, x_next});
  const bool front_constant = front.given || frontHeld();
  std::vector<MarginalizationBlock> blocks{
      {{x_front, MarginalBlockKind::kEgoPose, kEgoPoseSize}, true, front_constant},
      {{x_next, MarginalBlockKind::kEgoPose, kEgoPoseSize}, false, next.given}};
  // Without a usable result the next keyframe is held, as without marginalisation.
  marginal_prior_ = factors.empty() ? std::nullopt : marginalize(factors, blocks);
}

void EgoKeyframeWindow::prune(const std::deque<WindowFrame>& frames,
                              std::vector<EgoKeyframe>* dropped) {
  while (static_cast<int>(keyframes_.size()) > max_keyframes_) {
    const double* front = keyframes_.front().pose.data();
    const bool in_use = std::any_of(frames.begin(), frames.end(),
                                    [&](const WindowFrame& f) { return f.ego_block == front; });
    if (in_use) break;
    if (dropped != nullptr) dropped->push_back(keyframes_.front());
    if (config_.marginalize_ego_keyframes) {
      marginalizeFront();
    } else if (keyframes_.size() > 1 && !keyframes_[1].covariance && keyframes_[0].covariance) {
      // The next anchor was never solved for (rejected solves): at least the old anchor's
      // uncertainty, carried rigidly (its own odometry step is left out, a lower bound).
      keyframes_[1].covariance = marginalCovariance(keyframes_[1].pose.data(), Matrix6d::Zero());
    }
    keyframes_.pop_front();
  }
}

}  // namespace slammot
