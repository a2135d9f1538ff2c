#include "slammot/tracking/tracker.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "slammot/core/se3.hpp"
#include "slammot/tracking/ab3dmot_tracker.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"

namespace slammot {

struct Tracker::Impl {
  explicit Impl(const TrackerConfig& c) : config(c) {
    if (c.method == TrackerMethod::kAb3dmot) {
      ab3dmot.emplace(c);
    } else {
      graph.emplace(c);
    }
  }
  TrackerConfig config;
  std::optional<FactorGraphTracker> graph;
  std::optional<Ab3dmotTracker> ab3dmot;
  TrackerTimings timings;
  std::optional<double> last_stamp_s;
};

Tracker::Tracker(TrackerConfig config) : impl_(std::make_unique<Impl>(config)) {}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

std::vector<TrackOutput> Tracker::update(const std::vector<Detection>& detections_sensor,
                                         const Eigen::Isometry3d& T_world_ego, double stamp_s) {
  if (impl_->graph) {
    auto out = impl_->graph->update(detections_sensor, T_world_ego, stamp_s);
    impl_->timings = impl_->graph->lastTimings();
    return out;
  }
  if (!isValidPose(T_world_ego))
    throw std::invalid_argument("Tracker::update: invalid T_world_ego");
  if (!std::isfinite(stamp_s) || (impl_->last_stamp_s && !(stamp_s > *impl_->last_stamp_s))) {
    throw std::invalid_argument("Tracker::update: stamp_s must be finite and increase");
  }
  impl_->last_stamp_s = stamp_s;
  auto out = impl_->ab3dmot->update(detections_sensor, T_world_ego, stamp_s);
  impl_->timings = TrackerTimings{};
  impl_->timings.association_ms = impl_->ab3dmot->lastAssociationMs();
  return out;
}

const TrackerTimings& Tracker::lastTimings() const { return impl_->timings; }
const std::vector<TrackRevision>& Tracker::lastRevisions() const {
  static const std::vector<TrackRevision> kNone;
  return impl_->graph ? impl_->graph->lastRevisions() : kNone;
}
const std::vector<TrackOutput>& Tracker::lastUnreported() const {
  return impl_->graph ? impl_->graph->lastUnreported() : impl_->ab3dmot->lastUnreported();
}
const TrackerConfig& Tracker::config() const { return impl_->config; }

}  // namespace slammot
