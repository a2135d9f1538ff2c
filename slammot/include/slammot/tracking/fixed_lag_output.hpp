#pragma once
// A tracker's output delayed by a fixed number of frames (docs/method.md, "Lagged output"). Frame
// f is written once frames f+1..f+L have been seen, and those L frames decide two things that an
// online output cannot know at f:
//  - a track that is reported within them (it was tentative at f, or hidden by the report rule)
//    is reported at f as well, with its box of frame f;
//  - a coasted box (a reported track that took no detection at f) is dropped when its track dies
//    within them, or is no longer reported at their end, without taking a detection again: the
//    object was lost, and the prediction is where a lost track most often reports nothing real.
// Each box written is the track's latest estimate of that frame: the fixed-lag window's, smoothed
// by the frames after it (SlamMotFrameResult::revisions), where the window still holds it.
// L = 0 passes every frame through unchanged. Offline runs that have every frame get the same
// result by pushing them all and flushing; the decision at f never looks past f+L.

#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

#include "slammot/core/trajectory.hpp"

namespace slammot {

class FixedLagOutput {
 public:
  /// Throws std::invalid_argument on lag_frames < 0.
  explicit FixedLagOutput(int lag_frames);

  /// A frame that is final: its position in the pushed sequence (0 = first) and its tracks.
  using FinalFrame = std::pair<std::size_t, std::vector<TrackOutput>>;

  /// The next frame's reported tracks and its live unreported ones (SlamMotFrameResult). Returns
  /// the frame that became final, if one did (the frame pushed lag_frames pushes ago).
  /// `revisions` (SlamMotFrameResult::revisions) replace the boxes of pending frames: a frame is
  /// written with its tracks' latest window estimates.
  std::vector<FinalFrame> push(std::vector<TrackOutput> reported,
                               std::vector<TrackOutput> unreported,
                               const std::vector<TrackRevision>& revisions = {});
  /// Every frame not yet final, decided on the frames that exist (end of the stream).
  std::vector<FinalFrame> flush();

  int lagFrames() const { return lag_frames_; }

 private:
  struct Pending {
    std::vector<TrackOutput> reported;
    std::vector<TrackOutput> unreported;
  };
  /// The oldest pending frame's final tracks, given the pending frames after it.
  std::vector<TrackOutput> finalizeFront() const;
  bool keepCoast(int id) const;
  bool reportedLater(int id) const;
  void revise(const std::vector<TrackRevision>& revisions);

  int lag_frames_;
  std::deque<Pending> pending_;
  std::size_t next_final_ = 0;
};

}  // namespace slammot
