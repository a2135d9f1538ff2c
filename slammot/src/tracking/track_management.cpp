#include "slammot/tracking/track_management.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "slammot/core/angles.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/tracking/ctrv.hpp"
#include "slammot/tracking/duplicate_tracks.hpp"
#include "slammot/tracking/prediction_confidence.hpp"
#include "slammot/tracking/prediction_gate.hpp"

namespace slammot {
namespace {

Box3 detectionWorld(const WindowFrame& frame, int j) {
  return transformBox(fromEgoPoseBlock(frame.ego_block), frame.detections[j].box_sensor);
}

/// The detection's world pose with its yaw flipped by pi when it opposes `heading_rad`.
ObjectPoseBlock detectionPoseWorld(const TrackerConfig& config, const WindowFrame& frame, int j,
                                   double heading_rad) {
  const Box3 b = detectionWorld(frame, j);
  double yaw = b.yaw_rad;
  if (config.lifecycle.correct_yaw_flips && std::abs(angleDiff(yaw, heading_rad)) > M_PI / 2.0) {
    yaw = wrapAngle(yaw + M_PI);
  }
  return {b.center_m.x(), b.center_m.y(), b.center_m.z(), yaw};
}

/// Re-seats a track that takes detection j after a long coast
/// (LifecycleConfig::reacquire_min_misses): the state at the detection, speed and turn rate of the
/// chord from the last update, and a window restarted from there (its coasted nodes and their fixed
/// anchor are dropped).
void reseat(const TrackerConfig& config, Track& t, const WindowFrame& frame, int j) {
  ObjectNode& n = t.current();
  const ObjectPoseBlock z = detectionPoseWorld(config, frame, j, n.pose[3]);
  const double tau_s = n.stamp_s - t.last_update_stamp_s;
  const Eigen::Vector2d chord(z[0] - t.last_update_pose[0], z[1] - t.last_update_pose[1]);
  const Eigen::Vector2d heading(std::cos(z[3]), std::sin(z[3]));
  const double forward = chord.dot(heading) >= 0.0 ? 1.0 : -1.0;
  n.pose = z;
  if (tau_s > 0.0 && config.model(t.cls).constant_velocity_motion) {
    n.velocity = {chord.x() / tau_s, chord.y() / tau_s};  // the chord's mean velocity
  } else if (tau_s > 0.0) {
    // The chord gives the mean speed over the coast; a constant acceleration from the speed at the
    // last update ends at twice the mean less that speed (exact for a car braking to a light),
    // not reversing a car that drove forward.
    const double mean_speed_mps = forward * chord.norm() / tau_s;
    double speed_mps = 2.0 * mean_speed_mps - t.last_update_speed_mps;
    if (mean_speed_mps >= 0.0)
      speed_mps = std::max(speed_mps, 0.0);
    else
      speed_mps = std::min(speed_mps, 0.0);
    const double max_change_mps = config.lifecycle.reacquire_max_accel_mps2 * tau_s;
    speed_mps = std::clamp(speed_mps, t.last_update_speed_mps - max_change_mps,
                           t.last_update_speed_mps + max_change_mps);
    n.velocity = {speed_mps, angleDiff(z[3], t.last_update_pose[3]) / tau_s};
  }
  ObjectNode kept = n;
  t.nodes.clear();
  t.nodes.push_back(kept);
}

void absorbDetection(const TrackerConfig& config, Track& t, const WindowFrame& frame, int j) {
  const Detection& d = frame.detections[j];
  t.last_update_pose = detectionPoseWorld(config, frame, j, t.current().pose[3]);
  t.last_update_speed_mps =
      speedAlongHeading(t.state(), config.model(t.cls).constant_velocity_motion);
  t.P_post_world = fusedCovariance(trackPriorCovariance(config, t),
                                   detectionCovarianceWorld(config, d, frame.ego_block));
  t.c_pre = matchedConfidence(t.c_hat, d.confidence, config.confidence.alpha);  // Eq. 7
  t.last_det_confidence = d.confidence;
  t.last_det_raw_score = d.raw_score;
  t.raw_score_sum += d.raw_score;
  t.last_update_stamp_s = t.current().stamp_s;
  ++t.hits;
  t.confidence_sum += d.confidence;
  t.misses = 0;
  t.current().detection_index = j;
  const double w = config.lifecycle.size_smoothing;
  t.size_m = (1.0 - w) * t.size_m + w * d.box_sensor.size_m();
}

bool confirms(const ClassModel& m, const Track& t) { return t.hits >= m.confirm_hits; }

void miss(Track& t) {
  t.c_pre = t.c_hat;  // Eq. 1 only
  ++t.misses;
}

}  // namespace

void TrackManager::step(ObjectWindow& window) {
  if (window.empty()) return;
  const WindowFrame& frame = window.currentFrame();
  std::vector<char> used(frame.detections.size(), 0);
  auto& tracks = window.tracks();
  const auto& assoc = window.currentAssociations();
  for (std::size_t ti = 0; ti < tracks.size(); ++ti) {
    Track& t = tracks[ti];
    if (!t.velocity_initialised) continue;
    const int j = ti < assoc.size() ? assoc[ti] : -1;
    if (j >= 0 && !used[j]) {
      const int reacquire_min_misses = config_.lifecycle.reacquire_min_misses;
      const bool reacquired = reacquire_min_misses > 0 && t.misses >= reacquire_min_misses;
      if (reacquired) reseat(config_, t, frame, j);  // reads the last update: before absorbing
      absorbDetection(config_, t, frame, j);
      used[j] = 1;
      continue;
    }
    miss(t);
    if (t.nodes.size() >= 2) {  // unmatched: the motion model alone decides the current state
      const ObjectNode& prev = t.nodes[t.nodes.size() - 2];
      const CtrvState p =
          predictMotion({prev.pose, prev.velocity}, t.current().stamp_s - prev.stamp_s,
                        config_.model(t.cls).constant_velocity_motion);
      t.current().pose = p.pose;
      t.current().velocity = p.velocity;
    }
  }
  initialiseSecondHits(window, used);
  for (Track& t : tracks) {
    if (confirms(config_.model(t.cls), t)) t.confirmed = true;
  }
  std::vector<char> drop(tracks.size(), 0);
  for (std::size_t i : mergeDuplicateTracks(config_, tracks)) drop[i] = 1;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const ClassModel& m = config_.model(tracks[i].cls);
    const int limit = tracks[i].confirmed ? m.max_missed_frames : m.tentative_max_missed_frames;
    if (drop[i] || tracks[i].misses > limit) continue;
    if (kept != i) tracks[kept] = std::move(tracks[i]);
    ++kept;
  }
  tracks.resize(kept);
  birth(window, used);
}

void TrackManager::initialiseSecondHits(ObjectWindow& window, std::vector<char>& used) {
  const WindowFrame& frame = window.currentFrame();
  auto& tracks = window.tracks();
  // (distance, track id, track index, detection) of every admissible pair.
  std::vector<std::tuple<double, int, std::size_t, int>> pairs;
  for (std::size_t ti = 0; ti < tracks.size(); ++ti) {
    const Track& t = tracks[ti];
    if (t.velocity_initialised || t.nodes.size() < 2) continue;
    const ObjectNode& first = t.nodes[t.nodes.size() - 2];
    const double dt = t.current().stamp_s - first.stamp_s;
    const double gate = config_.model(t.cls).birth_max_speed_mps * dt;
    for (std::size_t j = 0; j < frame.detections.size(); ++j) {
      const Detection& d = frame.detections[j];
      if (used[j]) continue;
      if (config_.lifecycle.class_aware && kittiEvalClass(d.cls) != kittiEvalClass(t.cls)) continue;
      const Box3 b = detectionWorld(frame, static_cast<int>(j));
      const double dist =
          std::hypot(b.center_m.x() - first.pose[0], b.center_m.y() - first.pose[1]);
      if (dist <= gate) pairs.emplace_back(dist, t.id, ti, static_cast<int>(j));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> track_done(tracks.size(), 0);
  for (const auto& [dist, id, ti, j] : pairs) {
    (void)dist;
    (void)id;
    if (track_done[ti] || used[j]) continue;
    track_done[ti] = 1;
    used[j] = 1;
    Track& t = tracks[ti];
    ObjectNode& first = t.nodes[t.nodes.size() - 2];
    ObjectNode& second = t.current();
    const Box3 b = detectionWorld(frame, j);
    double yaw = b.yaw_rad;
    if (std::abs(angleDiff(yaw, first.pose[3])) > M_PI / 2.0) yaw = wrapAngle(yaw + M_PI);
    const double dt = second.stamp_s - first.stamp_s;
    const Eigen::Vector2d step(b.center_m.x() - first.pose[0], b.center_m.y() - first.pose[1]);
    double v = step.dot(Eigen::Vector2d(std::cos(first.pose[3]), std::sin(first.pose[3]))) / dt;
    const bool cv = config_.model(t.cls).constant_velocity_motion;
    if (!cv && v < 0.0 && step.norm() / dt > 1.0) {  // box heading backwards: cars drive forward
      first.pose[3] = wrapAngle(first.pose[3] + M_PI);
      yaw = wrapAngle(yaw + M_PI);
      v = -v;
    }
    second.pose = {b.center_m.x(), b.center_m.y(), b.center_m.z(), yaw};
    const ObjectVelocityBlock velocity = cv ? ObjectVelocityBlock{step.x() / dt, step.y() / dt}
                                            // free of the box heading
                                            : ObjectVelocityBlock{v, 0.0};
    first.velocity = velocity;
    second.velocity = velocity;
    t.velocity_initialised = true;
    absorbDetection(config_, t, frame, j);
  }
  for (std::size_t ti = 0; ti < tracks.size(); ++ti) {
    Track& t = tracks[ti];
    if (!t.velocity_initialised && !track_done[ti] && t.nodes.size() >= 2) miss(t);
  }
}

void TrackManager::birth(ObjectWindow& window, const std::vector<char>& used) {
  const WindowFrame& frame = window.currentFrame();
  for (std::size_t j = 0; j < frame.detections.size(); ++j) {
    const Detection& d = frame.detections[j];
    const ClassModel& m = config_.model(d.cls);
    if (used[j] || d.confidence < m.birth_min_confidence) continue;
    const Box3 b = detectionWorld(frame, static_cast<int>(j));
    Track t;
    t.id = next_id_++;
    t.cls = d.cls;
    t.size_m = d.box_sensor.size_m();
    t.c_pre = t.c_hat = kNewTrackConfidence;  // Eq. 7, first case
    t.last_det_confidence = d.confidence;
    t.last_det_raw_score = d.raw_score;
    t.raw_score_sum = d.raw_score;
    t.last_update_stamp_s = frame.stamp_s;
    t.last_update_pose = {b.center_m.x(), b.center_m.y(), b.center_m.z(), b.yaw_rad};
    t.P_post_world = detectionCovarianceWorld(config_, d, frame.ego_block);
    t.hits = 1;
    t.confidence_sum = d.confidence;
    t.confirmed = confirms(m, t);
    t.nodes.push_back({frame.frame_index,
                       frame.stamp_s,
                       {b.center_m.x(), b.center_m.y(), b.center_m.z(), b.yaw_rad},
                       {0.0, 0.0},
                       static_cast<int>(j)});
    window.tracks().push_back(std::move(t));
  }
}

}  // namespace slammot
