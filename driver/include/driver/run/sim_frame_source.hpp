#pragma once
// The simulator as a FrameSource: SUMO + Embree LiDAR (sim::SimulatedRun), then the detector
// emulator on each frame. One per process (libsumo).

#include <memory>

#include "driver/run/frame_source.hpp"

namespace slammot::sim {
struct Scenario;
struct DetectorConfig;
}  // namespace slammot::sim

namespace slammot::driver {

/// `detector`: the scenario's `detector:` block with its overrides (resolved_run.hpp).
std::unique_ptr<FrameSource> makeSimFrameSource(const sim::Scenario& scenario,
                                                const sim::DetectorConfig& detector);

/// Frame count of the scenario's simulation without starting it (duration / 0.1 s).
int scenarioFrameCount(const sim::Scenario& scenario);

}  // namespace slammot::driver
