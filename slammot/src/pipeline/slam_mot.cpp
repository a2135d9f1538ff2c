#include "slammot/pipeline/slam_mot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "slammot/core/se3.hpp"
#include "slammot/joint/dynamic_boxes.hpp"
#include "slammot/joint/ego_covariance.hpp"
#include "slammot/joint/ego_prediction.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/tracker.hpp"

namespace slammot {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

SlamMotConfig prepared(SlamMotConfig c) {
  c.odometry.remove_dynamic = c.remove_dynamic_points;
  validateOdometryConfig(c.odometry);
  validateJointConfig(c.joint);
  if (c.method == PipelineMethod::kAb3dmot) c.tracker.method = TrackerMethod::kAb3dmot;
  if (usesJointSolve(c.method) && c.tracker.method == TrackerMethod::kAb3dmot) {
    throw std::invalid_argument("SlamMotConfig.tracker.method: ab3dmot cannot run in the joint graph");
  }
  return c;
}

}  // namespace

struct SlamMot::Impl {
  explicit Impl(const SlamMotConfig& c) : config(prepared(c)), odometry(config.odometry) {
    if (usesJointSolve(config.method)) {
      backend = std::make_unique<JointBackend>(config.tracker, config.joint);
    } else {
      tracker = std::make_unique<Tracker>(config.tracker);
      if (config.joint.covariance_every_n_keyframes > 0) {
        chain_covariance = std::make_unique<OdometryChainCovariance>(config.joint);
      }
    }
  }

  Eigen::Isometry3d predictedPose(double stamp_s) const {
    if (poses.empty()) return Eigen::Isometry3d::Identity();
    if (poses.size() < 2) return poses.back().T_world_ego;
    return predictEgoConstantVelocity(poses.front(), poses.back(), stamp_s);
  }

  SlamMotConfig config;
  LidarOdometry odometry;
  std::unique_ptr<JointBackend> backend;  ///< Joint methods.
  std::unique_ptr<Tracker> tracker;       ///< separate, ab3dmot.
  std::unique_ptr<OdometryChainCovariance> chain_covariance;  ///< Their ego covariance (NEES).
  std::optional<OdometryResult> last_odometry;
  std::vector<StampedPose> poses;         ///< The last two outputs.
  std::vector<TrackOutput> last_tracks;
  double last_tracks_stamp_s = 0.0;
};

SlamMot::SlamMot(SlamMotConfig config) : impl_(std::make_unique<Impl>(config)) {}
SlamMot::~SlamMot() = default;
SlamMot::SlamMot(SlamMot&&) noexcept = default;
SlamMot& SlamMot::operator=(SlamMot&&) noexcept = default;

SlamMotFrameResult SlamMot::process(const Frame& frame, const Eigen::Isometry3d* T_world_ego_override) {
  Impl& m = *impl_;
  const auto t_start = Clock::now();
  if (!std::isfinite(frame.stamp_s) || (!m.poses.empty() && !(frame.stamp_s > m.poses.back().stamp_s))) {
    throw std::invalid_argument("SlamMot::process: frame " + std::to_string(frame.index) +
                                ": stamp_s must be finite and increase");
  }
  if (T_world_ego_override != nullptr && !isValidPose(*T_world_ego_override)) {
    throw std::invalid_argument("SlamMot::process: frame " + std::to_string(frame.index) +
                                ": invalid T_world_ego_override");
  }
  SlamMotFrameResult out;
  out.frame_index = frame.index;
  out.stamp_s = frame.stamp_s;

  if (T_world_ego_override != nullptr) {
    out.odometry_converged = true;
    out.is_keyframe = true;
    if (m.backend) {
      JointStepResult r = m.backend->stepWithGivenPose(*T_world_ego_override, frame.detections, frame.index,
                                                       frame.stamp_s);
      out.T_world_ego = r.T_world_ego;
      out.solve_ok = r.solve_ok;
      out.tracks = std::move(r.tracks);
      out.timings.association_ms = r.association_ms;
      out.timings.solve_ms = r.solve_ms;
    } else {
      out.T_world_ego = *T_world_ego_override;
      out.tracks = m.tracker->update(frame.detections, out.T_world_ego, frame.stamp_s);
      out.timings.association_ms = m.tracker->lastTimings().association_ms;
      out.timings.solve_ms = m.tracker->lastTimings().solve_ms;
    }
  } else {
    const auto t_odo = Clock::now();
    const Eigen::Isometry3d T_pred = m.backend ? m.backend->predictEgo(frame.stamp_s) : m.predictedPose(frame.stamp_s);
    std::vector<Box3> boxes;
    if (m.config.remove_dynamic_points) {
      const DynamicBoxOptions opt{m.config.dynamic_boxes_from_tracks, m.config.dynamic_boxes_from_detections,
                                  m.config.dynamic_min_detection_confidence, m.config.dynamic_track_min_speed_mps};
      boxes = dynamicBoxesSensor(m.last_tracks, m.last_tracks_stamp_s, frame.detections, frame.stamp_s, T_pred, opt);
    }
    const OdometryResult odo = m.odometry.registerScan(frame.points, frame.stamp_s, boxes);
    m.last_odometry = odo;
    out.timings.odometry_ms = msSince(t_odo);
    out.odometry_converged = odo.converged;
    out.is_keyframe = odo.is_keyframe;
    if (m.backend) {
      JointStepResult r = m.backend->step(odo, frame.detections, frame.index);
      out.T_world_ego = r.T_world_ego;
      out.ego_covariance = r.ego_covariance;
      out.solve_ok = r.solve_ok;
      out.tracks = std::move(r.tracks);
      out.timings.association_ms = r.association_ms;
      out.timings.solve_ms = r.solve_ms;
    } else {
      out.T_world_ego = isValidPose(odo.T_world_ego) ? odo.T_world_ego : T_pred;
      if (m.chain_covariance) out.ego_covariance = m.chain_covariance->add(odo, frame.index, T_pred);
      out.tracks = m.tracker->update(frame.detections, out.T_world_ego, frame.stamp_s);
      out.timings.association_ms = m.tracker->lastTimings().association_ms;
      out.timings.solve_ms = m.tracker->lastTimings().solve_ms;
    }
  }
  m.poses.push_back({frame.stamp_s, out.T_world_ego});
  if (m.poses.size() > 2) m.poses.erase(m.poses.begin());
  // Every confirmed track (coasting ones too) keeps its points out of the odometry; what is
  // reported follows the tracker's own rule (max_reported_misses), for every method and caller.
  m.last_tracks = out.tracks;
  m.last_tracks_stamp_s = frame.stamp_s;
  const TrackerConfig& tracker_config = m.config.tracker;
  out.tracks.erase(std::remove_if(out.tracks.begin(), out.tracks.end(),
                                  [&](const TrackOutput& t) { return !isReported(tracker_config, t); }),
                   out.tracks.end());
  out.timings.core_ms = msSince(t_start);
  return out;
}

std::vector<StampedPose> SlamMot::smoothedTrajectory() const {
  return impl_->backend ? impl_->backend->smoothedTrajectory() : std::vector<StampedPose>{};
}

const std::optional<OdometryResult>& SlamMot::lastOdometry() const { return impl_->last_odometry; }
const SlamMotConfig& SlamMot::config() const { return impl_->config; }
const std::vector<Eigen::Vector3f>& SlamMot::staticMapPoints() const { return impl_->odometry.mapPoints(); }

}  // namespace slammot
