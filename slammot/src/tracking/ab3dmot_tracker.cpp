#include "slammot/tracking/ab3dmot_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "slammot/core/angles.hpp"
#include "slammot/core/iou.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/hungarian.hpp"

namespace slammot {
namespace {

using Clock = std::chrono::steady_clock;

Eigen::Matrix<double, 7, 1> measurementOf(const Box3& b) {
  Eigen::Matrix<double, 7, 1> z;
  z << b.center_m.x(), b.center_m.y(), b.center_m.z(), wrapAngle(b.yaw_rad), b.length_m, b.width_m,
      b.height_m;
  return z;
}

}  // namespace

Ab3dmotTracker::Ab3dmotTracker(const TrackerConfig& config) : config_(config) {}

Box3 Ab3dmotTracker::boxOf(const State& x) {
  Box3 b;
  b.center_m = x.head<3>();
  b.yaw_rad = wrapAngle(x(3));
  b.length_m = x(4);
  b.width_m = x(5);
  b.height_m = x(6);
  return b;
}

void Ab3dmotTracker::predict(KalmanTrack& t) const {
  // x' = F x with position += velocity (one frame); P' = F P F^T + Q.
  Cov F = Cov::Identity();
  F(0, 7) = F(1, 8) = F(2, 9) = 1.0;
  Cov Q = Cov::Identity() * config_.ab3dmot.process_pos_variance;
  Q.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * config_.ab3dmot.process_vel_variance;
  t.x = F * t.x;
  t.x(3) = wrapAngle(t.x(3));
  t.P = F * t.P * F.transpose() + Q;
  ++t.age;
  ++t.time_since_update;
}

void Ab3dmotTracker::correct(KalmanTrack& t, const Box3& box_world) const {
  Eigen::Matrix<double, 7, 1> z = measurementOf(box_world);
  // Orientation correction (AB3DMOT): when the heading differs by more than 90 degrees the state is
  // turned by pi, then the measurement is brought within pi of the state.
  t.x(3) = wrapAngle(t.x(3));
  const double d = std::abs(z(3) - t.x(3));
  if (d > M_PI / 2.0 && d < 1.5 * M_PI) t.x(3) = wrapAngle(t.x(3) + M_PI);
  if (std::abs(z(3) - t.x(3)) >= 1.5 * M_PI) t.x(3) += z(3) > 0.0 ? 2.0 * M_PI : -2.0 * M_PI;
  Eigen::Matrix<double, 7, 10> H = Eigen::Matrix<double, 7, 10>::Zero();
  H.leftCols<7>().setIdentity();
  const Eigen::Matrix<double, 7, 7> R =
      Eigen::Matrix<double, 7, 7>::Identity() * config_.ab3dmot.measurement_variance;
  const Eigen::Matrix<double, 7, 7> S = H * t.P * H.transpose() + R;
  const Eigen::Matrix<double, 10, 7> K = t.P * H.transpose() * S.inverse();
  t.x += K * (z - H * t.x);
  t.x(3) = wrapAngle(t.x(3));
  t.P = (Cov::Identity() - K * H) * t.P;
  t.time_since_update = 0;
  ++t.hits;
}

TrackOutput Ab3dmotTracker::outputOf(const KalmanTrack& t, double dt) {
  TrackOutput o;
  o.id = t.id;
  o.cls = t.cls;
  o.box_world = boxOf(t.x);
  o.speed_mps = dt > 0.0 ? t.x.segment<2>(7).norm() / dt : 0.0;
  o.confidence = t.score;
  o.score = t.raw_score;
  o.updated = t.time_since_update == 0;
  o.age_frames = t.age;
  o.misses = t.time_since_update;
  // Filled like the factor-graph tracks' so a report_min_mean_confidence set for every method
  // (`--set tracker.report_min_mean_confidence=...`) filters ab3dmot too instead of hiding all.
  o.hits = t.hits;
  o.mean_confidence = t.confidence_sum / std::max(t.hits, 1);
  return o;
}

std::vector<TrackOutput> Ab3dmotTracker::collectOutputs(double dt) {
  std::vector<TrackOutput> out;
  const int min_hits = config_.ab3dmot.min_hits;
  unreported_.clear();
  for (const KalmanTrack& t : tracks_) {
    if (t.time_since_update >= config_.ab3dmot.max_age_frames) continue;
    const bool reported = t.hits >= min_hits || frame_count_ <= min_hits;
    (reported ? out : unreported_).push_back(outputOf(t, dt));
  }
  return out;
}

std::vector<TrackOutput> Ab3dmotTracker::update(const std::vector<Detection>& detections_sensor,
                                                const Eigen::Isometry3d& T_world_ego,
                                                double stamp_s) {
  const auto t0 = Clock::now();
  const double dt = frame_count_ > 0 ? stamp_s - last_stamp_s_ : 0.1;
  last_stamp_s_ = stamp_s;
  ++frame_count_;
  const std::vector<Detection> dets = filterDetections(config_, detections_sensor);
  std::vector<Box3> boxes;
  boxes.reserve(dets.size());
  for (const Detection& d : dets) boxes.push_back(transformBox(T_world_ego, d.box_sensor));
  for (KalmanTrack& t : tracks_) predict(t);

  // Hungarian on -IoU (different classes never pair), pairs under the IoU threshold rejected.
  Eigen::MatrixXd cost =
      Eigen::MatrixXd::Zero(static_cast<int>(dets.size()), static_cast<int>(tracks_.size()));
  for (std::size_t i = 0; i < dets.size(); ++i) {
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
      const bool same = !config_.lifecycle.class_aware ||
                        kittiEvalClass(dets[i].cls) == kittiEvalClass(tracks_[k].cls);
      cost(i, k) = same ? -iou3d(boxes[i], boxOf(tracks_[k].x)) : 0.0;
    }
  }
  const std::vector<int> det_to_track = solveAssignment(cost);
  for (std::size_t i = 0; i < dets.size(); ++i) {
    const int k = det_to_track[i];
    if (k >= 0 && -cost(i, k) >= config_.ab3dmot.iou_threshold) {
      correct(tracks_[k], boxes[i]);
      tracks_[k].score = dets[i].confidence;
      tracks_[k].raw_score = dets[i].raw_score;
      tracks_[k].confidence_sum += dets[i].confidence;
      continue;
    }
    KalmanTrack t;  // birth from every unmatched detection
    t.id = next_id_++;
    t.cls = dets[i].cls;
    t.x.head<7>() = measurementOf(boxes[i]);
    t.P.topLeftCorner<7, 7>() *= config_.ab3dmot.init_pos_variance;
    t.P.bottomRightCorner<3, 3>() *= config_.ab3dmot.init_vel_variance;
    t.score = dets[i].confidence;
    t.raw_score = dets[i].raw_score;
    t.confidence_sum = dets[i].confidence;
    tracks_.push_back(t);
  }

  std::vector<TrackOutput> out = collectOutputs(dt);
  const int max_age = config_.ab3dmot.max_age_frames;
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [&](const KalmanTrack& t) { return t.time_since_update >= max_age; }),
      tracks_.end());
  association_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return out;
}

}  // namespace slammot
