#include "slammot/joint/batch_history.hpp"

#include <limits>
#include <map>
#include <utility>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "slammot/factors/constant_velocity_factor.hpp"
#include "slammot/factors/ctrv_motion_factor.hpp"
#include "slammot/factors/ego_pose_prior_factor.hpp"
#include "slammot/factors/max_mixture_perception_factor.hpp"
#include "slammot/factors/odometry_factor.hpp"
#include "slammot/joint/solve_guard.hpp"
#include "slammot/tracking/association_rounds.hpp"
#include "slammot/tracking/ctrv.hpp"
#include "slammot/tracking/object_window.hpp"

namespace slammot {

void BatchHistory::recordFrame(int frame_index, double stamp_s, int keyframe_serial,
                               const Eigen::Isometry3d& T_kf_ego,
                               const std::vector<Detection>& detections_kf) {
  frame_slot_[frame_index] = frames_.size();
  frames_.push_back({frame_index, stamp_s, keyframe_serial, T_kf_ego, detections_kf});
}

void BatchHistory::recordKeyframes(const std::vector<EgoKeyframe>& keyframes) {
  keyframes_.insert(keyframes_.end(), keyframes.begin(), keyframes.end());
}

void BatchHistory::recordTracks(const std::vector<Track>& tracks) {
  for (const Track& t : tracks) {
    if (!t.velocity_initialised) continue;  // single sightings carry no motion
    TrackRecord& rec = tracks_[t.id];
    rec.track = t;
    rec.track.nodes.clear();
    for (const ObjectNode& n : t.nodes) rec.nodes[n.frame_index] = n;
  }
}

namespace {

/// The ego half of the batch problem: every keyframe, its prior (if any) and odometry factor.
void addEgoFactors(ceres::Problem& problem, std::map<int, EgoKeyframe>& kfs,
                   const JointConfig& joint) {
  for (auto& [serial, kf] : kfs) {
    problem.AddParameterBlock(kf.pose.data(), kEgoPoseSize, makeEgoPoseManifold().release());
    if (kf.given) problem.SetParameterBlockConstant(kf.pose.data());
    if (kf.has_prior) {
      problem.AddResidualBlock(
          EgoPosePriorFactor::Create(kf.T_odom_kf, joint.prior_sigma_translation_m,
                                     joint.prior_sigma_rotation_rad),
          nullptr, kf.pose.data());  // Eq. 13, e_p
    }
    const auto prev = kfs.find(serial - 1);
    if (kf.has_odometry && prev != kfs.end()) {
      problem.AddResidualBlock(OdometryFactor::Create(kf.T_prevkf_kf, kf.sqrt_information), nullptr,
                               prev->second.pose.data(), kf.pose.data());  // Eq. 9
    }
  }
}

}  // namespace

Trajectory BatchHistory::smooth(const TrackerConfig& tracker, const JointConfig& joint,
                                const std::deque<EgoKeyframe>& live) const {
  // Working copies of every keyframe, by serial (contiguous: the window only drops its oldest).
  std::map<int, EgoKeyframe> kfs;
  for (const EgoKeyframe& kf : keyframes_) kfs[kf.serial] = kf;
  for (const EgoKeyframe& kf : live) kfs[kf.serial] = kf;
  std::map<int, TrackRecord> tracks = tracks_;

  ceres::Problem problem;
  addEgoFactors(problem, kfs, joint);
  const double held_gate = std::numeric_limits<double>::infinity();  // associations are held
  for (auto& [id, rec] : tracks) {
    ObjectNode* prev = nullptr;
    const CtrvNoiseConfig& q = tracker.model(rec.track.cls).process_noise;
    for (auto& [frame_index, node] : rec.nodes) {
      problem.AddParameterBlock(node.pose.data(), kObjectPoseSize);
      problem.AddParameterBlock(node.velocity.data(), kObjectVelocitySize);
      if (prev != nullptr) {
        const double dt = node.stamp_s - prev->stamp_s;
        problem.AddResidualBlock(CtrvMotionFactor::Create(dt, ctrvMotionSqrtInformation(q, dt)),
                                 nullptr, prev->pose.data(), prev->velocity.data(),
                                 node.pose.data());  // Eq. 11
        problem.AddResidualBlock(ConstantVelocityFactor::Create(velocitySqrtInformation(q, dt)),
                                 nullptr, prev->velocity.data(), node.velocity.data());  // Eq. 12
      }
      prev = &node;
      const auto slot = frame_slot_.find(frame_index);
      if (node.detection_index < 0 || slot == frame_slot_.end()) continue;
      const FrameRecord& f = frames_[slot->second];
      const auto kf = kfs.find(f.keyframe_serial);
      if (kf == kfs.end() || node.detection_index >= static_cast<int>(f.detections_kf.size()))
        continue;
      Track as_of_node = rec.track;
      as_of_node.nodes = {node};  // the yaw-flip test looks at the state of that frame
      std::vector<PerceptionComponent> held{
          perceptionComponentFor(tracker, as_of_node, f.detections_kf[node.detection_index],
                                 node.detection_index, kf->second.pose.data())};
      problem.AddResidualBlock(MaxMixturePerceptionFactor::Create(std::move(held), 1.0, held_gate),
                               nullptr, node.pose.data(), kf->second.pose.data());  // Eq. 10
    }
  }

  const ceres::Solver::Options options = objectGraphSolverOptions(joint.batch_max_iterations);
  guardedSolve(options, problem, joint.max_cost_increase_ratio);  // rejected: online values stay

  Trajectory out;
  out.reserve(frames_.size());
  for (const FrameRecord& f : frames_) {
    const auto kf = kfs.find(f.keyframe_serial);
    if (kf == kfs.end()) continue;
    out.push_back({f.stamp_s, fromEgoPoseBlock(kf->second.pose.data()) * f.T_kf_ego});
  }
  return out;
}

}  // namespace slammot
