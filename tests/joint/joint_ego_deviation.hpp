#pragma once
// The joint backend's ego against the odometry it was given, over a synthetic sequence.

#include <algorithm>
#include <vector>

#include "slammot/joint/joint_backend.hpp"
#include "synthetic_joint_sequence.hpp"

namespace slammot::test {

/// Largest distance between the joint ego output and the odometry's pose over the sequence.
inline double maxDeviationFromOdometry(const JointConfig& jc,
                                       const std::vector<JointSequenceFrame>& seq) {
  JointBackend backend(trackerConfigFor(TrackerMethod::kConf), jc);
  double worst = 0.0;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const JointStepResult r = backend.step(seq[k].odometry, seq[k].detections, static_cast<int>(k));
    worst = std::max(
        worst, (r.T_world_ego.translation() - seq[k].odometry.T_world_ego.translation()).norm());
  }
  return worst;
}

}  // namespace slammot::test
