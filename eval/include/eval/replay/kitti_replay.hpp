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

#include "eval/metrics/trajectory_error.hpp"
#include "eval/replay/kitti_sequence.hpp"
#include "eval/run/core_settings.hpp"
#include "slammot/pipeline/slam_mot.hpp"

namespace slammot::eval {

enum class ReplayMode { kAuto, kFull, kTrackingOnly };

struct KittiReplayConfig {
  KittiInputPaths inputs;
  std::vector<std::string> methods;  ///< Pipeline method names (conf, conf-pred, ...).
  std::filesystem::path out;         ///< Results go to <out>/<method>/data/<seq>.txt.
  /// Score calibration spec (parseScoreCalibration), or "auto": identity when every raw score of
  /// the replayed detections lies in [0, 1], else sigmoid; the choice is printed and recorded.
  std::string score_calibration = "auto";
  ReplayMode mode = ReplayMode::kAuto;
  double frame_period_s = 0.1;  ///< KITTI sweeps are 10 Hz.
  bool progress = true;         ///< Progress bar on stderr.
  /// tracker/odometry/joint settings (`--set tracker.beta=20`), on every method's defaults.
  CoreSettingsYaml core;
};

struct MethodReplayResult {
  std::string method;
  long frames = 0;
  double wall_s = 0.0;     ///< Time inside the pipeline's process() calls, all sequences.
  StageTimings total;      ///< Stage timings summed over frames.
  std::filesystem::path data_dir;   ///< <out>/<method>/data: KITTI result files.
  std::filesystem::path poses_dir;  ///< <out>/<method>/poses: T_world_ego per frame, LiDAR frame.
  /// Per sequence (config order), the pipeline's T_world_ego per frame.
  std::vector<std::vector<Eigen::Isometry3d>> T_world_ego;
  /// Full mode with ego poses known for every sequence (oxts or --poses, which the pipeline does
  /// not see then): the ATE of T_world_ego against them, pooled over the sequences.
  std::optional<AteResult> ate;
};

struct KittiReplayResult {
  bool full_mode = false;
  std::string mode;                 ///< Human-readable mode line.
  std::string ego_source;           ///< Per-sequence sources, summarised.
  std::string score_calibration;    ///< The spec used (toString).
  std::string score_calibration_note;
  double raw_score_min = 0.0, raw_score_max = 0.0;
  long detections = 0;
  std::vector<SequenceSpec> sequences;
  double load_s = 0.0;              ///< Reading every input file.
  std::vector<MethodReplayResult> methods;
};

/// Runs every method over every sequence; `log` receives the mode line and per-method summaries.
/// Throws std::runtime_error for missing inputs (naming them), KittiParseError for bad files,
/// std::invalid_argument for an unknown method or a forced full mode without scans.
KittiReplayResult runKittiReplay(const KittiReplayConfig& config, std::ostream& log);

}  // namespace slammot::eval
