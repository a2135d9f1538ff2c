#pragma once
// The KITTI replay (issue 9): feeds KITTI tracking sequences to the SLAMMOT pipeline as the same
// Frame stream the simulator produces, and writes KITTI tracking result files per method.
// Mode (a) full SLAMMOT when every frame's velodyne scan is present; (b) tracking-only otherwise,
// with ego poses from a pose file, oxts, or none (tracking in the sensor frame, as AB3DMOT does).

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "driver/replay/kitti_sequence.hpp"
#include "driver/run/core_settings.hpp"
#include "eval/metrics/trajectory_error.hpp"
#include "slammot/pipeline/slam_mot.hpp"

namespace slammot::driver {

enum class ReplayMode { kAuto, kFull, kTrackingOnly };

struct KittiReplayConfig {
  KittiInputPaths inputs;
  /// The methods with their core configs, resolved once at the edge (resolveMethods; the
  /// replay gives a sensor-frame tracker to sequences without ego poses).
  std::vector<MethodSetup> methods;
  std::filesystem::path out;  ///< Results go to <out>/<method>/data/<seq>.txt.
  /// Score calibration spec (parseScoreCalibration), or "auto": identity when every raw score of
  /// the replayed detections lies in [0, 1], else sigmoid; the choice is printed and recorded.
  std::string score_calibration = "auto";
  ReplayMode mode = ReplayMode::kAuto;
  double frame_period_s = 0.1;  ///< KITTI sweeps are 10 Hz.
  bool progress = true;         ///< Progress bar on stderr.
  /// The tracker/odometry/joint blocks (`--set tracker.beta=20`) behind `methods`, kept to be
  /// recorded in results.json.
  CoreBlocks core;
};

struct MethodReplayResult {
  std::string method;
  long frames = 0;
  double wall_s = 0.0;  ///< Time inside the pipeline (StageTimings::core_ms), all sequences.
  StageTimings total;   ///< Stage timings summed over frames.
  std::filesystem::path data_dir;   ///< <out>/<method>/data: KITTI result files.
  std::filesystem::path poses_dir;  ///< <out>/<method>/poses: T_world_ego per frame, LiDAR frame.
  /// Per sequence (config order), the pipeline's T_world_ego per frame.
  std::vector<std::vector<Eigen::Isometry3d>> T_world_ego;
  /// Full mode with ego poses known for every sequence (oxts or --poses, which the pipeline does
  /// not see then): the ATE of T_world_ego against them, pooled over the sequences.
  std::optional<eval::AteResult> ate;
};

struct KittiReplayResult {
  bool full_mode = false;
  std::string mode;               ///< Human-readable mode line.
  std::string ego_source;         ///< Per-sequence sources, summarised.
  std::string score_calibration;  ///< The spec used (toString).
  std::string score_calibration_note;
  double raw_score_min = 0.0, raw_score_max = 0.0;
  long detections = 0;
  std::vector<SequenceSpec> sequences;
  double load_s = 0.0;  ///< Reading every input file.
  std::vector<MethodReplayResult> methods;
};

/// Runs every method over every sequence; `log` receives the mode line and per-method summaries.
/// Throws std::runtime_error for missing inputs (naming them), KittiParseError for bad files,
/// std::invalid_argument for no method or a forced full mode without scans. Every method runs in
/// lockstep over each sequence in turn (run_loop.hpp, kitti_frame_source.hpp).
KittiReplayResult runKittiReplay(const KittiReplayConfig& config, std::ostream& log);

}  // namespace slammot::driver
