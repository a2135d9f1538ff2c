#pragma once
// A tiny synthetic frame stream (no SUMO): the ego drives along +x at 5 m/s; car 1 drives beside
// it in the next lane, car 2 comes the other way. Car 1 is not detected for `gap_length` frames
// from `gap_start`. Detections carry small seeded noise and the GT id they came from.

#include <filesystem>
#include <vector>

#include "driver/run/frame_source.hpp"
#include "driver/run/method_evaluation.hpp"
#include "driver/run/run_record.hpp"

namespace slammot::test {

struct SyntheticStreamConfig {
  int frames = 40;
  int gap_start = 15;
  int gap_length = 4;
  unsigned seed = 7;
};

std::vector<driver::StreamFrame> syntheticStream(const SyntheticStreamConfig& config = {});

/// The stream run through the given methods on ground-truth ego poses, and its evaluation.
struct SyntheticRun {
  driver::RunRecord record;
  driver::RunEvaluation evaluation;
};
SyntheticRun runSynthetic(const std::vector<std::string>& methods,
                          const SyntheticStreamConfig& config = {}, bool parallel = true);

/// A fresh empty folder under the system temp dir (removed first if it exists).
std::filesystem::path freshTempDir(const std::string& name);

}  // namespace slammot::test
