#pragma once
// Track management of the factor-graph tracker (Sec. III-D, last paragraph): confidence updates of
// matched/missed tracks (Eq. 7), two-point initialisation of newborn tracks, births from unmatched
// confident detections, confirmation, and deletion after N missed frames.

#include "slammot/tracking/object_window.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

class TrackManager {
 public:
  explicit TrackManager(const TrackerConfig& config) : config_(config) {}

  /// Call once per frame after the window's last resolveAssociations(). In order:
  ///  1. tracks in the graph: matched -> Eq. 7, hits+1, misses = 0; missed -> c = c_hat, misses+1,
  ///     current state = CTRV prediction of the previous one;
  ///  2. newborn tracks (one hit, no velocity yet) take the nearest remaining detection of their
  ///     class within birth_max_speed_mps * dt; velocity from the two points;
  ///  3. confirmation at confirm_hits; deletion when misses exceed max_missed_frames (confirmed) or
  ///     tentative_max_missed_frames (tentative);
  ///  4. every detection still unused with c_det >= birth_min_confidence starts a track (c = 1).
  /// Each detection feeds at most one track; ties are broken by cost, then by the lower track id.
  void step(ObjectWindow& window);

  int nextId() const { return next_id_; }

 private:
  void initialiseSecondHits(ObjectWindow& window, std::vector<char>& used);
  void birth(ObjectWindow& window, const std::vector<char>& used);

  TrackerConfig config_;
  int next_id_ = 1;
};

}  // namespace slammot
