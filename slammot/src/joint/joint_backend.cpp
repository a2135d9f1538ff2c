#include "slammot/joint/joint_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "slammot/core/se3.hpp"
#include "slammot/core/stopwatch.hpp"
#include "slammot/joint/ego_covariance.hpp"
#include "slammot/joint/ego_covariance_model.hpp"
#include "slammot/joint/ego_prediction.hpp"
#include "slammot/joint/ego_trust.hpp"
#include "slammot/joint/solve_guard.hpp"
#include "slammot/tracking/association_rounds.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"

namespace slammot {
namespace {

using Clock = std::chrono::steady_clock;

const TrackerConfig& checkedTracker(const TrackerConfig& c) {
  if (c.method == TrackerMethod::kAb3dmot) {
    throw std::invalid_argument("JointBackend: ab3dmot is a filter, not a factor-graph tracker");
  }
  return c;
}

}  // namespace

JointBackend::JointBackend(const TrackerConfig& tracker, const JointConfig& joint)
    : tracker_config_(checkedTracker(tracker)),
      config_((validateJointConfig(joint), joint)),
      ego_(joint, std::max(tracker.window.window_frames, 2) + 1),
      objects_(tracker),
      manager_(tracker) {
  if (config_.keep_history_for_batch) history_ = std::make_unique<BatchHistory>();
}

void JointBackend::checkStamp(double stamp_s) const {
  if (!std::isfinite(stamp_s)) throw std::invalid_argument("JointBackend: non-finite stamp_s");
  if (!last_poses_.empty() && !(stamp_s > last_poses_.back().stamp_s)) {
    throw std::invalid_argument("JointBackend: stamp_s must increase (got " +
                                std::to_string(stamp_s) + " after " +
                                std::to_string(last_poses_.back().stamp_s) + ")");
  }
}

Eigen::Isometry3d JointBackend::predictEgo(double stamp_s) const {
  if (last_poses_.empty()) return Eigen::Isometry3d::Identity();
  if (last_poses_.size() < 2) return last_poses_.back().T_world_ego;
  return predictEgoConstantVelocity(last_poses_.front(), last_poses_.back(), stamp_s);
}

JointStepResult JointBackend::step(const OdometryResult& odometry,
                                   const std::vector<Detection>& detections_sensor,
                                   int frame_index) {
  checkStamp(odometry.stamp_s);
  const EgoAnchor anchor = ego_.addOdometry(odometry, frame_index, predictEgo(odometry.stamp_s));
  return run(anchor, detections_sensor, frame_index, odometry.stamp_s);
}

JointStepResult JointBackend::stepWithGivenPose(const Eigen::Isometry3d& T_world_ego,
                                                const std::vector<Detection>& detections_sensor,
                                                int frame_index, double stamp_s) {
  checkStamp(stamp_s);
  if (!isValidPose(T_world_ego))
    throw std::invalid_argument("JointBackend: invalid given T_world_ego");
  const EgoAnchor anchor = ego_.addGivenPose(T_world_ego, frame_index, stamp_s);
  return run(anchor, detections_sensor, frame_index, stamp_s);
}

void JointBackend::beginFrame(const EgoAnchor& anchor,
                              const std::vector<Detection>& detections_sensor, int frame_index,
                              double stamp_s) {
  // Asynchronous estimation: detections of this frame become virtual measurements in the
  // keyframe it is tied to, Z' = T_kf_ego Z (identity for a keyframe itself).
  std::vector<Detection> detections_kf = filterDetections(tracker_config_, detections_sensor);
  for (Detection& d : detections_kf) d.box_sensor = transformBox(anchor.T_kf_ego, d.box_sensor);
  if (history_)
    history_->recordFrame(frame_index, stamp_s, anchor.keyframe_serial, anchor.T_kf_ego,
                          detections_kf);
  objects_.beginFrame(frame_index, stamp_s, std::move(detections_kf), anchor.block);
  sensor_in_keyframe_.emplace_back(frame_index, anchor.T_kf_ego.translation());
  while (sensor_in_keyframe_.size() > objects_.frames().size()) sensor_in_keyframe_.pop_front();
  std::vector<EgoKeyframe> dropped;
  ego_.prune(objects_.frames(), history_ ? &dropped : nullptr);
  if (history_) history_->recordKeyframes(dropped);
}

void JointBackend::solve(const EgoAnchor& anchor, JointStepResult& out) {
  // Where the odometry put the keyframes before this frame's solves: the reference of the
  // divergence check.
  std::vector<Eigen::Isometry3d> before;
  for (const EgoKeyframe& kf : ego_.keyframes()) before.push_back(fromEgoPoseBlock(kf.pose.data()));
  const SolutionCheck ego_moved_too_far = [&]() -> std::string {
    const auto& kfs = ego_.keyframes();
    for (std::size_t i = 0; i < kfs.size(); ++i) {
      const Eigen::Isometry3d d = before[i].inverse() * fromEgoPoseBlock(kfs[i].pose.data());
      if (d.translation().norm() > config_.max_ego_correction_m ||
          rotationAngle(d) > config_.max_ego_correction_rad) {
        return "ego keyframe " + std::to_string(kfs[i].serial) + " moved beyond max_ego_correction";
      }
    }
    return {};
  };

  // A rejected joint solve (failed, non-finite, cost up, ego moved implausibly) is undone; the
  // frame then keeps the odometry's ego state and solves the objects alone on it, so tracking
  // goes on. Should that fail too, the objects keep their predicted state.
  bool hold_ego = false;
  const bool turning_rule = aspectRuleApplies();
  const bool decouple = config_.decouple_ego_below_speed_mps > 0.0 ||
                        config_.couple_ego_min_track_hits > 0 || turning_rule;
  EgoDecoupling decoupling{config_.decouple_ego_below_speed_mps, config_.couple_ego_min_track_hits,
                           [this](const double* block) { return ego_.heldCopy(block); }};
  // The anchor's covariance is carried from keyframe to keyframe, so it is solved for on every
  // keyframe once any is reported (the next anchor's, and the newest's).
  const bool want_covariance = anchor.new_keyframe && config_.covariance_every_n_keyframes > 0;
  std::vector<ResidualNoise> noise;  // the odometry factors' calibrated noise (sandwich)
  const AssociationRoundHooks hooks{
      [&](ceres::Problem& problem) {
        noise.clear();
        ego_.addToProblem(problem, hold_ego, decouple, &noise);
        // Eq. 10-12, after the ego blocks.
        objects_.addToProblem(problem, decouple ? &decoupling : nullptr);
        if (turning_rule && !hold_ego) holdEgoOfTurningAspects(problem);
        return true;
      },
      [&](const ceres::Solver::Options& options, ceres::Problem& problem) {
        const GuardedSolveResult g = guardedSolve(options, problem, config_.max_cost_increase_ratio,
                                                  hold_ego ? SolutionCheck{} : ego_moved_too_far);
        if (g.ok) return RoundVerdict::kAccepted;
        out.solve_ok = false;
        out.solve_message = g.reason;
        if (hold_ego) return RoundVerdict::kFinal;
        hold_ego = true;
        return RoundVerdict::kRedo;
      },
      [&](ceres::Problem& problem) {
        if (want_covariance && !hold_ego) updateCovariances(problem, anchor, noise, out);
      }};
  const AssociationRoundsResult rounds =
      runAssociationRounds(objects_, config_.solver_max_iterations,
                           tracker_config_.window.max_association_rounds, hooks);
  out.solve_ms = rounds.solve_ms;
  out.solve_rounds = rounds.solve_rounds;
}

bool JointBackend::aspectRuleApplies() const {
  // Given poses (tracking-only replay) cannot move: the rule is then left out, so the replay's
  // problem is the object window's own.
  const auto& kfs = ego_.keyframes();
  return config_.decouple_ego_above_aspect_change_rad > 0.0 &&
         std::any_of(kfs.begin(), kfs.end(), [](const EgoKeyframe& k) { return !k.given; });
}

void JointBackend::holdEgoOfTurningAspects(ceres::Problem& problem) {
  const auto& frames = objects_.frames();
  const SensorAtFrame sensor_at = [&](int frame_index) -> std::optional<Eigen::Vector3d> {
    const auto f = std::find_if(frames.begin(), frames.end(),
                                [&](const WindowFrame& w) { return w.frame_index == frame_index; });
    const auto s = std::find_if(sensor_in_keyframe_.begin(), sensor_in_keyframe_.end(),
                                [&](const auto& p) { return p.first == frame_index; });
    if (f == frames.end() || s == sensor_in_keyframe_.end()) return std::nullopt;
    return fromEgoPoseBlock(f->ego_block) * s->second;
  };
  const HeldEgoBlock held = [this](const double* block) { return ego_.heldCopy(block); };
  for (const Track& t : objects_.tracks()) {
    if (aspectChange(t, sensor_at) > config_.decouple_ego_above_aspect_change_rad)
      holdEgoOfTrack(problem, t, held);
  }
}

void JointBackend::updateCovariances(ceres::Problem& problem, const EgoAnchor& anchor,
                                     const std::vector<ResidualNoise>& noise,
                                     JointStepResult& out) {
  const auto& kfs = ego_.keyframes();
  // The second oldest keyframe becomes the anchor when the window slides.
  const double* next_anchor = kfs.size() > 1 ? kfs[1].pose.data() : anchor.block;
  const auto conditional = egoBlockCovariances(problem, {next_anchor, anchor.block}, noise,
                                               config_.covariance_object_noise_scale);
  std::optional<Matrix6d> marginal[2];
  for (int k = 0; k < 2; ++k) {
    if (!conditional[k]) continue;
    const double* block = k == 0 ? next_anchor : anchor.block;
    marginal[k] = config_.propagate_anchor_covariance
                      ? ego_.marginalCovariance(block, *conditional[k])
                      : *conditional[k];
  }
  for (int k = 0; k < 2; ++k) {
    if (marginal[k]) ego_.setCovariance(k == 0 ? next_anchor : anchor.block, *marginal[k]);
  }
  if (!covarianceDue(config_, anchor.keyframe_serial) || !marginal[1]) return;
  // The newest keyframe's own error against the map (its scan, its turn) is not carried on.
  const auto newest = std::find_if(
      kfs.begin(), kfs.end(), [&](const EgoKeyframe& k) { return k.pose.data() == anchor.block; });
  out.ego_covariance = *marginal[1];
  if (newest != kfs.end()) {
    *out.ego_covariance += keyframeCovarianceTerm(
        config_, newest->scan_covariance, newest->T_prevkf_kf, fromEgoPoseBlock(anchor.block));
  }
}

JointStepResult JointBackend::run(const EgoAnchor& anchor,
                                  const std::vector<Detection>& detections_sensor, int frame_index,
                                  double stamp_s) {
  const auto t_start = Clock::now();
  JointStepResult out;
  out.odometry_valid = anchor.odometry_valid;
  out.is_keyframe = anchor.new_keyframe;
  out.keyframe_serial = anchor.keyframe_serial;

  beginFrame(anchor, detections_sensor, frame_index, stamp_s);
  solve(anchor, out);
  manager_.step(objects_);
  if (history_) history_->recordTracks(objects_.tracks());

  out.T_world_ego = fromEgoPoseBlock(anchor.block) * anchor.T_kf_ego;
  for (const Track& t : objects_.tracks()) {
    (t.confirmed ? out.tracks : out.tentative).push_back(toTrackOutput(t, tracker_config_));
    if (tracker_config_.lifecycle.output_lag_frames > 0) appendRevisions(t, out.revisions);
  }
  last_poses_.push_back({stamp_s, out.T_world_ego});
  if (last_poses_.size() > 2) last_poses_.erase(last_poses_.begin());
  out.association_ms = msSince(t_start) - out.solve_ms;
  return out;
}

Trajectory JointBackend::smoothedTrajectory() const {
  if (!history_) return {};
  return history_->smooth(tracker_config_, config_, ego_.keyframes());
}

}  // namespace slammot
