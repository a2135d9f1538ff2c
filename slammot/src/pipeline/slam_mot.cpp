#include "slammot/pipeline/slam_mot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

#include "slammot/core/se3.hpp"
#include "slammot/core/stopwatch.hpp"
#include "slammot/joint/dynamic_boxes.hpp"
#include "slammot/joint/ego_covariance.hpp"
#include "slammot/joint/ego_covariance_model.hpp"
#include "slammot/joint/ego_prediction.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/tracker.hpp"

namespace slammot {
namespace {

using Clock = std::chrono::steady_clock;

SlamMotConfig prepared(SlamMotConfig c) {
  c.odometry.remove_dynamic = c.remove_dynamic_points;
  validateOdometryConfig(c.odometry);
  validateJointConfig(c.joint);
  if (c.method == PipelineMethod::kAb3dmot) c.tracker.method = TrackerMethod::kAb3dmot;
  if (usesJointSolve(c.method) && c.tracker.method == TrackerMethod::kAb3dmot) {
    throw std::invalid_argument(
        "SlamMotConfig.tracker.method: ab3dmot cannot run in the joint graph");
  }
  return c;
}

/// What the tracking step gets from the pose step: the given pose, or the odometry of the scan.
struct EgoInput {
  const Eigen::Isometry3d* given = nullptr;  ///< Set: tracking-only replay, no odometry.
  OdometryResult odometry;                   ///< Without `given`: this frame's registration.
  Eigen::Isometry3d T_pred = Eigen::Isometry3d::Identity();  ///< Without `given`: the prediction.
};

}  // namespace

struct SlamMot::Impl {
  explicit Impl(const SlamMotConfig& c) : config(prepared(c)), odometry(config.odometry) {
    if (usesJointSolve(config.method)) {
      backend = std::make_unique<JointBackend>(config.tracker, config.joint);
    } else {
      tracker = std::make_unique<Tracker>(config.tracker);
      if (config.joint.covariance_every_n_keyframes > 0) {
        chain_covariance = std::make_unique<MapReferencedCovariance>(config.joint);
      }
    }
  }

  Eigen::Isometry3d predictedPose(double stamp_s) const {
    if (poses.empty()) return Eigen::Isometry3d::Identity();
    if (poses.size() < 2) return poses.back().T_world_ego;
    return predictEgoConstantVelocity(poses.front(), poses.back(), stamp_s);
  }

  EgoInput pose(const Frame& frame, const Eigen::Isometry3d* given, SlamMotFrameResult& out);
  void track(const Frame& frame, const EgoInput& ego, SlamMotFrameResult& out);

  SlamMotConfig config;
  LidarOdometry odometry;
  std::unique_ptr<JointBackend> backend;                      ///< Joint methods.
  std::unique_ptr<Tracker> tracker;                           ///< separate, ab3dmot.
  std::unique_ptr<MapReferencedCovariance> chain_covariance;  ///< Their ego covariance (NEES).
  std::optional<OdometryResult> last_odometry;
  std::vector<StampedPose> poses;  ///< The last two outputs.
  std::vector<TrackOutput> last_tracks;
  double last_tracks_stamp_s = 0.0;
};

/// The given pose, or the scan registered from the prediction with the dynamic boxes removed.
EgoInput SlamMot::Impl::pose(const Frame& frame, const Eigen::Isometry3d* given,
                             SlamMotFrameResult& out) {
  EgoInput ego;
  if (given != nullptr) {
    ego.given = given;
    out.odometry_converged = true;
    out.is_keyframe = true;
    return ego;
  }
  const auto t_odo = Clock::now();
  ego.T_pred = backend ? backend->predictEgo(frame.stamp_s) : predictedPose(frame.stamp_s);
  std::vector<Box3> boxes;
  if (config.remove_dynamic_points) {
    const DynamicBoxOptions opt{
        config.dynamic_boxes_from_tracks, config.dynamic_boxes_from_detections,
        config.dynamic_min_detection_confidence, config.dynamic_track_min_speed_mps};
    boxes = dynamicBoxesSensor(last_tracks, last_tracks_stamp_s, frame.detections, frame.stamp_s,
                               ego.T_pred, opt);
  }
  ego.odometry = odometry.registerScan(frame.points, frame.stamp_s, boxes);
  last_odometry = ego.odometry;
  out.timings.odometry_ms = msSince(t_odo);
  out.odometry_converged = ego.odometry.converged;
  out.is_keyframe = ego.odometry.is_keyframe;
  return ego;
}

/// Tracking on that pose: the joint graph (which corrects it) or the tracker (which keeps it).
void SlamMot::Impl::track(const Frame& frame, const EgoInput& ego, SlamMotFrameResult& out) {
  if (backend) {
    JointStepResult r =
        ego.given != nullptr
            ? backend->stepWithGivenPose(*ego.given, frame.detections, frame.index, frame.stamp_s)
            : backend->step(ego.odometry, frame.detections, frame.index);
    out.T_world_ego = r.T_world_ego;
    if (ego.given == nullptr) out.ego_covariance = r.ego_covariance;
    out.solve_ok = r.solve_ok;
    out.tracks = std::move(r.tracks);
    out.unreported = std::move(r.tentative);
    out.revisions = std::move(r.revisions);
    out.timings.association_ms = r.association_ms;
    out.timings.solve_ms = r.solve_ms;
    return;
  }
  if (ego.given != nullptr) {
    out.T_world_ego = *ego.given;
  } else {
    out.T_world_ego = isValidPose(ego.odometry.T_world_ego) ? ego.odometry.T_world_ego : ego.T_pred;
    if (chain_covariance) out.ego_covariance = chain_covariance->add(ego.odometry);
  }
  out.tracks = tracker->update(frame.detections, out.T_world_ego, frame.stamp_s);
  out.unreported = tracker->lastUnreported();
  out.revisions = tracker->lastRevisions();
  out.timings.association_ms = tracker->lastTimings().association_ms;
  out.timings.solve_ms = tracker->lastTimings().solve_ms;
}

SlamMot::SlamMot(SlamMotConfig config) : impl_(std::make_unique<Impl>(config)) {}
SlamMot::~SlamMot() = default;
SlamMot::SlamMot(SlamMot&&) noexcept = default;
SlamMot& SlamMot::operator=(SlamMot&&) noexcept = default;

SlamMotFrameResult SlamMot::process(const Frame& frame,
                                    const Eigen::Isometry3d* T_world_ego_override) {
  Impl& m = *impl_;
  const auto t_start = Clock::now();
  if (!std::isfinite(frame.stamp_s) ||
      (!m.poses.empty() && !(frame.stamp_s > m.poses.back().stamp_s))) {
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
  m.track(frame, m.pose(frame, T_world_ego_override, out), out);

  m.poses.push_back({frame.stamp_s, out.T_world_ego});
  if (m.poses.size() > 2) m.poses.erase(m.poses.begin());
  // Every confirmed track (coasting ones too) keeps its points out of the odometry; what is
  // reported follows the tracker's own rule (max_reported_misses), for every method and caller.
  m.last_tracks = out.tracks;
  m.last_tracks_stamp_s = frame.stamp_s;
  const TrackerConfig& tracker_config = m.config.tracker;
  const auto hidden =
      std::stable_partition(out.tracks.begin(), out.tracks.end(),
                            [&](const TrackOutput& t) { return isReported(tracker_config, t); });
  std::move(hidden, out.tracks.end(), std::back_inserter(out.unreported));
  out.tracks.erase(hidden, out.tracks.end());
  out.timings.core_ms = msSince(t_start);
  return out;
}

std::vector<StampedPose> SlamMot::smoothedTrajectory() const {
  return impl_->backend ? impl_->backend->smoothedTrajectory() : std::vector<StampedPose>{};
}

const std::optional<OdometryResult>& SlamMot::lastOdometry() const { return impl_->last_odometry; }
const SlamMotConfig& SlamMot::config() const { return impl_->config; }
const std::vector<Eigen::Vector3f>& SlamMot::staticMapPoints() const {
  return impl_->odometry.mapPoints();
}

}  // namespace slammot
