#pragma once
// `slammot bench [SCENARIO] [--frames N]`: simulator cost per frame by stage, with the mean
// against docs/targets.md's targets.

#include <ostream>
#include <string>

namespace slammot::driver {

struct BenchOptions {
  std::string scenario = "intersection-occlusion";  ///< Name in scenarios/ or a YAML path.
  int frames = 0;                                   ///< Stop after N frames (0: all).
};

/// Simulates the scenario and prints the per-stage table to `out`; a missed target is marked,
/// not an error. Returns the exit code: 0, or 1 when the scenario produced no frames.
int benchCommand(const BenchOptions& options, std::ostream& out, std::ostream& err);

}  // namespace slammot::driver
