#pragma once
// The ego trajectories of a run as files under trajectories/ (docs/cli.md): per method and for the
// ground truth, TUM (`<name>_ego.tum`) and KITTI odometry layout (`<name>_ego_lidar.txt`), 6-DoF
// poses of the LiDAR (= ego) frame in the scenario's world frame, plus FRAMES.txt saying so.
// Estimates are moved by the known start (knownStartAlignment) like the static map, so
// `evo_ape tum trajectories/gt_ego.tum trajectories/conf_ego.tum` (no alignment) reproduces the
// run's ATE.

#include <string>
#include <utility>
#include <vector>

#include "driver/run/run_record.hpp"

namespace slammot::driver {

/// (file name relative to the run folder, content), ground truth first, then methods in order.
/// A method whose estimate does not have one pose per frame gets no file (it has no ATE either).
std::vector<std::pair<std::string, std::string>> runTrajectoryFiles(const RunRecord& run);

}  // namespace slammot::driver
