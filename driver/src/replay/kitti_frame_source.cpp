#include "driver/replay/kitti_frame_source.hpp"

#include <chrono>

#include "eval/kitti/point_times.hpp"
#include "eval/kitti/velodyne.hpp"
#include "slammot/core/stopwatch.hpp"

namespace slammot::driver {
namespace {

class KittiFrameSource : public FrameSource {
 public:
  KittiFrameSource(const KittiSequenceInput& sequence, bool with_scans, double frame_period_s)
      : in_(sequence), with_scans_(with_scans), period_s_(frame_period_s) {}

  bool next(StreamFrame& out) override {
    if (next_ >= in_.spec.num_frames) return false;
    const auto t0 = std::chrono::steady_clock::now();
    const auto f = static_cast<std::size_t>(next_);
    out = StreamFrame{};
    out.frame.index = next_;
    out.frame.stamp_s = next_ * period_s_;
    out.frame.detections = in_.detections[f];
    if (with_scans_) {
      out.frame.points = eval::readVelodyneBin(in_.scans[f]);
      if (!in_.point_times.empty())
        out.frame.points.time_offset_s =
            eval::readPointTimes(in_.point_times[f], out.frame.points.size());
    }
    out.sim_ms = msSince(t0);
    ++next_;
    return true;
  }
  int frameCountHint() const override { return in_.spec.num_frames; }

 private:
  const KittiSequenceInput& in_;
  bool with_scans_;
  double period_s_;
  int next_ = 0;
};

class GivenPoseStage : public PoseStage {
 public:
  explicit GivenPoseStage(const std::vector<Eigen::Isometry3d>& T_world_ego)
      : poses_(T_world_ego) {}
  SharedPose step(const Frame& frame, const GroundTruthFrame& /*gt*/) override {
    SharedPose out;
    if (!poses_.empty()) out.T_world_ego = poses_[static_cast<std::size_t>(frame.index)];
    out.valid = true;
    return out;
  }

 private:
  const std::vector<Eigen::Isometry3d>& poses_;
};

}  // namespace

std::unique_ptr<FrameSource> makeKittiFrameSource(const KittiSequenceInput& sequence,
                                                  bool with_scans, double frame_period_s) {
  return std::make_unique<KittiFrameSource>(sequence, with_scans, frame_period_s);
}

std::unique_ptr<PoseStage> makeGivenPoseStage(const std::vector<Eigen::Isometry3d>& T_world_ego) {
  return std::make_unique<GivenPoseStage>(T_world_ego);
}

}  // namespace slammot::driver
