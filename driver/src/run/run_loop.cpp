#include "driver/run/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "driver/run/stop_signal.hpp"
#include "slammot/tracking/fixed_lag_output.hpp"

namespace slammot::driver {
namespace {

bool anyUsesSharedPose(const std::vector<std::unique_ptr<MethodRunner>>& runners) {
  return std::any_of(runners.begin(), runners.end(),
                     [](const auto& r) { return r->usesSharedPose(); });
}

}  // namespace

RunRecord runLockstep(FrameSource& source, PoseStage* poses,
                      std::vector<std::unique_ptr<MethodRunner>>& runners, int max_frames,
                      const ProgressFn& progress, bool parallel) {
  if (anyUsesSharedPose(runners) && poses == nullptr)
    throw std::invalid_argument("runLockstep: a method needs the shared pose stage");
  RunRecord record;
  std::vector<FixedLagOutput> lagged;  // each method's tracks, final lag frames later
  for (const auto& r : runners) {
    record.methods.push_back(MethodRecord{r->name(), {}, {}, {}, {}});
    lagged.emplace_back(r->outputLagFrames());
  }
  auto place = [&](std::size_t m, std::vector<FixedLagOutput::FinalFrame> frames) {
    for (auto& [f, tracks] : frames) record.methods[m].tracks[f] = std::move(tracks);
  };
  const int hint = source.frameCountHint();
  const int total = max_frames > 0 ? (hint > 0 ? std::min(hint, max_frames) : max_frames) : hint;

  StreamFrame in;
  int done = 0;
  while ((max_frames <= 0 || done < max_frames) && source.next(in)) {
    throwIfStopped();
    SharedPose shared;
    try {
      if (anyUsesSharedPose(runners)) shared = poses->step(in.frame, in.gt);
      // Methods are independent of each other: step them side by side on the same frame.
      std::vector<MethodStep> steps(runners.size());
      auto stepOne = [&](std::size_t m) { steps[m] = runners[m]->step(in.frame, shared); };
      if (parallel) {
        tbb::parallel_for(std::size_t{0}, runners.size(), stepOne);
      } else {
        for (std::size_t m = 0; m < runners.size(); ++m) stepOne(m);
      }
      for (std::size_t m = 0; m < runners.size(); ++m) {
        auto& rec = record.methods[m];
        rec.estimate.push_back({in.frame.stamp_s, steps[m].T_world_ego});
        rec.tracks.emplace_back();
        place(m, lagged[m].push(std::move(steps[m].tracks), std::move(steps[m].unreported),
                                steps[m].revisions));
        rec.timings.push_back(steps[m].timings);
        if (steps[m].ego_covariance)
          rec.ego_covariances.emplace_back(rec.estimate.size() - 1, *steps[m].ego_covariance);
      }
    } catch (const std::exception& e) {
      throw std::runtime_error("frame " + std::to_string(in.frame.index) + ": " + e.what());
    }
    in.gt.point_hit_id.clear();
    in.gt.point_hit_id.shrink_to_fit();
    record.stream.detections.push_back(std::move(in.frame.detections));
    record.stream.detection_source_ids.push_back(std::move(in.detection_source_ids));
    record.stream.gt.push_back(std::move(in.gt));
    record.stream.sim_ms.push_back(in.sim_ms);
    ++done;
    if (progress) progress(done, std::max(total, done));
  }
  for (std::size_t m = 0; m < runners.size(); ++m) place(m, lagged[m].flush());
  return record;
}

}  // namespace slammot::driver
