#pragma once
// The tracker facade: one entry point for every method (conf, conf-pred, fg3dmot, ab3dmot).

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/tracking/tracker_config.hpp"
#include "slammot/tracking/tracker_timings.hpp"

namespace slammot {

class Tracker {
 public:
  explicit Tracker(TrackerConfig config);
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  /// Detections in the sensor frame of this scan, T_world_ego the ego pose for it, stamps strictly
  /// increasing. Returns the reported tracks (confirmed ones; `updated` false when only predicted).
  /// Throws std::invalid_argument on a non-finite/invalid pose or a non-increasing stamp.
  std::vector<TrackOutput> update(const std::vector<Detection>& detections_sensor,
                                  const Eigen::Isometry3d& T_world_ego, double stamp_s);
  const TrackerTimings& lastTimings() const;
  /// The last update's live tracks that it did not return (tentative, or hidden by the report
  /// rule): what a lagged output may still report (fixed_lag_output.hpp).
  const std::vector<TrackOutput>& lastUnreported() const;
  /// The last update's window estimates of earlier frames (none for ab3dmot, a filter).
  const std::vector<TrackRevision>& lastRevisions() const;
  const TrackerConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slammot
