#pragma once
// A source of frames with their ground truth: the simulator (sim_frame_source.hpp) or a stream
// held in memory (tests, replays). The run loop pulls one frame at a time and hands it to every
// method, so the simulation runs once per process (libsumo allows one simulation per process).

#include <string>
#include <vector>

#include "slammot/core/frame.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::driver {

struct StreamFrame {
  Frame frame;          ///< Points + detections, what the core sees.
  GroundTruthFrame gt;  ///< What the evaluation sees.
  double sim_ms = 0.0;  ///< Time spent producing the frame (simulation + detector).
  /// Per detection, the GT id it came from (-1: false positive); empty when the source cannot say.
  std::vector<int> detection_source_ids;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Fills `out` with the next frame; false at the end of the stream.
  virtual bool next(StreamFrame& out) = 0;
  /// Expected number of frames (for the progress bar); may be an estimate.
  virtual int frameCountHint() const = 0;
};

/// Frames given up front (synthetic streams, tests).
class VectorFrameSource : public FrameSource {
 public:
  explicit VectorFrameSource(std::vector<StreamFrame> frames) : frames_(std::move(frames)) {}
  bool next(StreamFrame& out) override {
    if (next_ >= frames_.size()) return false;
    out = frames_[next_++];
    return true;
  }
  int frameCountHint() const override { return static_cast<int>(frames_.size()); }

 private:
  std::vector<StreamFrame> frames_;
  std::size_t next_ = 0;
};

}  // namespace slammot::driver
