#include "slammot/tracking/factor_graph_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "slammot/core/se3.hpp"
#include "slammot/core/stopwatch.hpp"
#include "slammot/tracking/association_rounds.hpp"
#include "slammot/tracking/ctrv.hpp"

namespace slammot {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

std::vector<Detection> filterDetections(const TrackerConfig& config,
                                        const std::vector<Detection>& detections) {
  std::vector<Detection> out;
  out.reserve(detections.size());
  for (const Detection& d : detections) {
    if (!d.box_sensor.allFinite() || !std::isfinite(d.confidence)) continue;
    if (d.confidence < config.lifecycle.min_detection_confidence) continue;
    out.push_back(d);
  }
  return out;
}

double trackScore(const Track& track, double drop_per_miss) {
  const double mean = track.raw_score_sum / std::max(track.hits, 1);
  return std::max(mean, track.last_det_raw_score) - drop_per_miss * track.misses;
}

TrackOutput toTrackOutput(const Track& track, const TrackerConfig& config) {
  const bool constant_velocity = config.model(track.cls).constant_velocity_motion;
  TrackOutput o;
  o.id = track.id;
  o.cls = track.cls;
  o.box_world = track.boxWorld();
  o.speed_mps = speedAlongHeading(track.state(), constant_velocity);
  o.yaw_rate_radps = constant_velocity ? 0.0 : track.current().velocity[1];
  o.confidence = track.c_pre;
  o.score = trackScore(track, config.lifecycle.score_drop_per_miss);
  o.updated = track.misses == 0;
  o.age_frames = track.age_frames;
  o.misses = track.misses;
  o.hits = track.hits;
  o.mean_confidence = track.confidence_sum / std::max(track.hits, 1);
  return o;
}

void appendRevisions(const Track& track, std::vector<TrackRevision>& out) {
  // The window holds one node per processed frame, so a node's age is its place from the back:
  // a caller whose frame indices skip (dropped frames) still revises the frame it means.
  const std::size_t n = track.nodes.size();
  for (std::size_t k = 0; k + 1 < n; ++k)
    out.push_back({track.id, static_cast<int>(n - 1 - k), track.boxAt(track.nodes[k])});
}

bool isReported(const TrackerConfig& config, const TrackOutput& track) {
  const ClassModel& m = config.model(track.cls);
  return track.misses <= m.max_reported_misses &&
         track.mean_confidence >= m.report_min_mean_confidence;
}

FactorGraphTracker::FactorGraphTracker(const TrackerConfig& config)
    : config_(config), window_(config), manager_(config) {}

std::vector<TrackOutput> FactorGraphTracker::update(const std::vector<Detection>& detections_sensor,
                                                    const Eigen::Isometry3d& T_world_ego,
                                                    double stamp_s) {
  if (!isValidPose(T_world_ego))
    throw std::invalid_argument("Tracker::update: invalid T_world_ego");
  if (!std::isfinite(stamp_s)) throw std::invalid_argument("Tracker::update: non-finite stamp_s");
  if (!window_.empty() && !(stamp_s > window_.currentFrame().stamp_s)) {
    throw std::invalid_argument("Tracker::update: stamp_s must increase");
  }
  timings_ = TrackerTimings{};
  const auto t_start = Clock::now();
  ego_blocks_.push_back(toEgoPoseBlock(T_world_ego));
  window_.beginFrame(frame_index_++, stamp_s, filterDetections(config_, detections_sensor),
                     ego_blocks_.back().data());
  while (ego_blocks_.size() > window_.frames().size()) ego_blocks_.pop_front();

  const AssociationRoundHooks hooks{
      [this](ceres::Problem& problem) {
        for (EgoPoseBlock& ego : ego_blocks_) {
          problem.AddParameterBlock(ego.data(), kEgoPoseSize);
          problem.SetParameterBlockConstant(ego.data());  // tracking-only: the pose stream is given
        }
        window_.addToProblem(problem);
        return problem.NumResidualBlocks() > 0;
      },
      [](const ceres::Solver::Options& options, ceres::Problem& problem) {
        ceres::Solver::Summary summary;
        ceres::Solve(options, &problem, &summary);
        return RoundVerdict::kAccepted;
      },
      {}};
  const AssociationRoundsResult rounds = runAssociationRounds(
      window_, config_.window.solver_max_iterations, config_.window.max_association_rounds, hooks);
  timings_.solve_ms = rounds.solve_ms;
  timings_.solve_rounds = rounds.solve_rounds;
  manager_.step(window_);

  std::vector<TrackOutput> out;
  unreported_.clear();
  revisions_.clear();
  for (const Track& t : window_.tracks()) {
    if (config_.lifecycle.output_lag_frames > 0) appendRevisions(t, revisions_);
    TrackOutput o = toTrackOutput(t, config_);
    (t.confirmed && isReported(config_, o) ? out : unreported_).push_back(std::move(o));
  }
  timings_.association_ms = msSince(t_start) - timings_.solve_ms;
  return out;
}

}  // namespace slammot
