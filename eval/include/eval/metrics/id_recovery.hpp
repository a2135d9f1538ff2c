#pragma once
// ID recovery after missed detections: for every GT object and every run of k consecutive frames
// in which it had no detection (the caller lists those frames: natural occlusion and forced gaps
// alike), whether the track matched to it just before the run is the track matched to it first
// after the run. Rate per k.

#include <map>
#include <vector>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/mot_sequence.hpp"

namespace slammot::eval {

struct IdRecoveryConfig {
  /// After the gap, look this many frames for the first one where the object is matched again;
  /// none within the window counts as not recovered.
  int max_frames_after_gap = 5;
};

struct IdRecoveryCount {
  int gaps = 0;       ///< Gaps of this length that could be judged.
  int recovered = 0;  ///< Same track before and after.
  double rate() const { return gaps > 0 ? static_cast<double>(recovered) / gaps : 0.0; }
};

struct IdRecoveryResult {
  std::map<int, IdRecoveryCount> by_gap;  ///< Gap length k (frames) -> counts.
  IdRecoveryCount total;
};

/// `undetected_frames[gt_id]`: the frame indices in which that object had no detection. A gap is
/// judged only when the object is matched in the frame just before it and is in the frame after
/// it, not ignored there (a gap ending on an object too sparse to score is no test of recovery).
IdRecoveryResult evaluateIdRecovery(const MotSequence& sequence, const SequenceMatches& matches,
                                    const std::map<int, std::vector<int>>& undetected_frames,
                                    const IdRecoveryConfig& config = {});

/// Adds the counts of `b` to `a` (to combine sequences).
void accumulate(IdRecoveryResult& a, const IdRecoveryResult& b);

}  // namespace slammot::eval
