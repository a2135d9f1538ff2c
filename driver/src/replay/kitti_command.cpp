#include "driver/replay/kitti_command.hpp"

#include <chrono>
#include <ctime>
#include <exception>

#include "driver/replay/kitti_replay.hpp"
#include "driver/replay/kitti_replay_report.hpp"
#include "driver/replay/replay_trajectories.hpp"
#include "driver/report/report.hpp"
#include "driver/run/core_settings.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "eval/run_paths.hpp"

namespace slammot::driver {

namespace {

ReplayMode parseMode(const std::string& mode) {
  if (mode == "auto") return ReplayMode::kAuto;
  if (mode == "full") return ReplayMode::kFull;
  if (mode == "tracking") return ReplayMode::kTrackingOnly;
  throw std::invalid_argument("--mode '" + mode + "': use auto, full or tracking");
}

PoseFileFrame parsePoseFrame(const std::string& frame) {
  if (frame == "camera") return PoseFileFrame::kCamera;
  if (frame == "lidar") return PoseFileFrame::kLidar;
  throw std::invalid_argument("--poses-frame '" + frame + "': use camera or lidar");
}

/// The --set overrides merged into the (empty) core blocks: no scenario, so no other block.
CoreBlocks coreBlocksFromSets(const std::vector<std::string>& sets) {
  CoreBlocks core;
  for (const std::string& text : sets) {
    const SetOverride s = parseSetOverride(text);
    if (!isCoreBlock(s.block))
      throw std::invalid_argument("--set '" + text +
                                  "': slammot kitti takes tracker.*, odometry.* "
                                  "or joint.* (no scenario, so no " +
                                  s.block + " block)");
    setYamlKey(coreBlock(core, s.block), s.path, s.value, "--set " + text);
  }
  return core;
}

/// The options as a replay configuration; any error here is a usage or configuration error.
KittiReplayConfig replayConfig(const KittiCommandOptions& options) {
  KittiReplayConfig config;
  config.inputs.root = options.root;
  config.inputs.detections = options.detections;
  // A root written by `slammot export` carries its detections and seqmap.
  const std::filesystem::path root(options.root);
  if (options.detections.empty()) {
    if (!std::filesystem::is_directory(root / "detections"))
      throw std::invalid_argument("--detections is required (no folder " +
                                  (root / "detections").string() + ")");
    config.inputs.detections = root / "detections";
  }
  if (!options.seqmap.empty())
    config.inputs.seqmap = options.seqmap;
  else if (std::filesystem::exists(root / "evaluate_tracking.seqmap"))
    config.inputs.seqmap = root / "evaluate_tracking.seqmap";
  config.inputs.allow_seqmap_mismatch = options.allow_seqmap_mismatch;
  if (!options.poses.empty()) config.inputs.poses_dir = options.poses;
  config.inputs.poses_frame = parsePoseFrame(options.poses_frame);
  // One core config per method, resolved once, before any input is read.
  const std::vector<PipelineMethod> methods = parseMethodSelection(options.methods);
  config.core = coreBlocksFromSets(options.sets);
  config.methods = resolveMethods(methods, config.core, "--set");
  config.score_calibration = options.score_calibration;
  if (config.score_calibration != "auto") eval::parseScoreCalibration(config.score_calibration);
  config.mode = parseMode(options.mode);
  config.progress = !options.quiet;
  config.out = options.out.empty() ? eval::defaultRunDir(".", "kitti", std::time(nullptr))
                                   : std::filesystem::path(options.out);
  if (options.iou_thresholds.empty()) throw std::invalid_argument("--iou needs a threshold");
  for (const double iou : options.iou_thresholds)
    if (!(iou > 0.0 && iou <= 1.0))
      throw std::invalid_argument("--iou " + std::to_string(iou) + " is not in (0, 1]");
  checkRunFolder(config.out, options.force, "kitti");
  return config;
}

}  // namespace

int kittiCommand(const KittiCommandOptions& options, std::ostream& out, std::ostream& err) {
  KittiReplayConfig config;
  try {
    config = replayConfig(options);
  } catch (const std::exception& e) {
    err << "slammot kitti: error: " << e.what() << "\n";
    return 2;  // usage or configuration (README "Exit codes")
  }
  try {
    if (config.inputs.poses_dir && !std::filesystem::is_directory(*config.inputs.poses_dir))
      throw std::runtime_error("pose folder not found: " + options.poses);
    RunFolder folder(config.out, options.force, "kitti");
    const auto t0 = std::chrono::steady_clock::now();
    const KittiReplayResult result = runKittiReplay(config, out);
    writeReplayTrajectories(config, result);
    std::vector<KittiMethodReport> reports;
    if (canEvaluateKittiReplay(config, result)) {
      KittiReplayReportConfig rc;
      rc.iou_thresholds = options.iou_thresholds;
      rc.sweep = options.sweep;
      reports = evaluateKittiReplay(config, result, rc);
      out << "\n" << kittiReplayTable(reports);
    } else {
      out << "kitti: no label_02 for every sequence under " << config.inputs.root.string()
          << ": result files written, nothing scored\n";
    }
    writeKittiReplayOutputs(config, result, reports);
    if (options.report) {
      const ReportOutcome report =
          writeKittiReport(config.out, reports.empty() ? "nothing scored (no label_02)\n"
                                                       : kittiReplayTable(reports));
      if (!report.warning.empty()) err << "slammot kitti: warning: " << report.warning << "\n";
    }
    const double total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out << "kitti: wrote " << (config.out / "results.json").string() << " (" << total_s
        << " s in all)\n";
    throwIfStopped();
    folder.complete();
    return 0;
  } catch (const std::exception& e) {
    err << "slammot kitti: error: " << e.what() << "\n";
    return failureExitCode(1);
  }
}

}  // namespace slammot::driver
