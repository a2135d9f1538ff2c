#include "driver/run/sim_frame_source.hpp"

#include <chrono>
#include <cmath>

#include "sim/detector/detector_config.hpp"
#include "sim/detector/detector_emulator.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace slammot::driver {
namespace {

class SimFrameSource : public FrameSource {
 public:
  SimFrameSource(const sim::Scenario& scenario, const sim::DetectorConfig& detector)
      : run_(scenario), detector_(detector) {}

  bool next(StreamFrame& out) override {
    if (!run_.next(sim_frame_)) return false;
    const auto t0 = std::chrono::steady_clock::now();
    out.frame = std::move(sim_frame_.frame);
    out.gt = std::move(sim_frame_.gt);
    out.frame.detections = detector_.detect(out.frame, out.gt);
    out.detection_source_ids = detector_.lastSourceIds();
    const double detect_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const auto& t = sim_frame_.timings;
    out.sim_ms = t.sumo_ms + t.scene_ms + t.raycast_ms + t.gt_ms + detect_ms;
    return true;
  }
  int frameCountHint() const override { return run_.frameCount(); }

 private:
  sim::SimulatedRun run_;
  sim::DetectorEmulator detector_;
  sim::SimFrame sim_frame_;
};

}  // namespace

std::unique_ptr<FrameSource> makeSimFrameSource(const sim::Scenario& scenario,
                                                const sim::DetectorConfig& detector) {
  return std::make_unique<SimFrameSource>(scenario, detector);
}

int scenarioFrameCount(const sim::Scenario& scenario) {
  return static_cast<int>(std::lround(scenario.duration_s / 0.1));
}

}  // namespace slammot::driver
