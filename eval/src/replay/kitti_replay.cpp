#include "eval/replay/kitti_replay.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <stdexcept>

#include "eval/kitti/point_times.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/result_writer.hpp"
#include "eval/kitti/velodyne.hpp"
#include "eval/run/flood_watch.hpp"
#include "eval/replay/replay_trajectories.hpp"
#include "eval/run/progress_bar.hpp"
#include "eval/run/stop_signal.hpp"
#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot::eval {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Reads every sequence; with "auto" the calibration is decided from the raw score range.
std::vector<KittiSequenceInput> loadAll(const KittiReplayConfig& config,
                                        const std::vector<SequenceSpec>& specs,
                                        KittiReplayResult& result) {
  const bool automatic = config.score_calibration == "auto";
  ScoreCalibration cal = automatic ? parseScoreCalibration("sigmoid")
                                   : parseScoreCalibration(config.score_calibration);
  std::vector<KittiSequenceInput> inputs;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SequenceSpec& spec : specs) {
    inputs.push_back(loadKittiSequence(config.inputs, spec, cal));
    for (const auto& frame : inputs.back().detections) {
      for (const Detection& d : frame) {
        lo = std::min(lo, d.raw_score), hi = std::max(hi, d.raw_score);
        ++result.detections;
      }
    }
  }
  result.raw_score_min = result.detections ? lo : 0.0;
  result.raw_score_max = result.detections ? hi : 0.0;
  char range[96];
  std::snprintf(range, sizeof(range), "raw scores span [%.4g, %.4g]", result.raw_score_min,
                result.raw_score_max);
  if (automatic) {
    if (result.detections == 0 || (lo >= 0.0 && hi <= 1.0)) {
      cal = parseScoreCalibration("identity");
      for (auto& in : inputs)
        for (auto& frame : in.detections)
          for (Detection& d : frame) d.confidence = d.raw_score;
    }
    result.score_calibration_note = std::string("auto: ") + range +
                                    (cal.kind == ScoreCalibration::kIdentity
                                         ? ", inside [0, 1]: identity"
                                         : ", not inside [0, 1]: logits, sigmoid") +
                                    " (override with --score-calibration)";
  } else {
    result.score_calibration_note = std::string("given: ") + range;
  }
  result.score_calibration = toString(cal);
  return inputs;
}

std::string summariseEgo(const std::vector<KittiSequenceInput>& inputs) {
  std::map<std::string, int> kinds;
  for (const auto& in : inputs) kinds[in.ego_source.substr(0, in.ego_source.find(" /"))] += 1;
  std::string out;
  for (const auto& [kind, n] : kinds)
    out += (out.empty() ? "" : "; ") + kind + " x" + std::to_string(n);
  return out;
}

void decideMode(const KittiReplayConfig& config, const std::vector<KittiSequenceInput>& inputs,
                KittiReplayResult& result) {
  long frames = 0, scans = 0, timed = 0;
  bool complete = true;
  std::string missing;
  for (const auto& in : inputs) {
    frames += in.spec.num_frames;
    scans += in.scans_found;
    timed += static_cast<long>(in.point_times.size());
    if (in.scans.empty()) {
      complete = false;
      if (missing.size() < 200)
        missing += " " + in.spec.name + " (" + std::to_string(in.scans_found) + "/" +
                   std::to_string(in.spec.num_frames) + ")";
    }
  }
  if (config.mode == ReplayMode::kFull && !complete)
    throw std::invalid_argument("full mode needs every velodyne scan; incomplete:" + missing);
  result.full_mode = config.mode != ReplayMode::kTrackingOnly && complete;
  const std::string scan_note =
      "velodyne scans: " + std::to_string(scans) + " of " + std::to_string(frames) + " frames";
  // Only an export carries per-point times (KITTI's scans have none): said only when present.
  const std::string times_note =
      timed ? ", deskewed with their point times" : std::string();
  result.ego_source = summariseEgo(inputs);
  result.mode = result.full_mode
                    ? "full SLAMMOT (LiDAR odometry + joint graph; " + scan_note + times_note + ")"
                    : "tracking-only (" + scan_note + "; ego poses: " + result.ego_source + ")";
}

MethodReplayResult replayMethod(const KittiReplayConfig& config, const std::string& method,
                                const std::vector<KittiSequenceInput>& inputs, bool full_mode,
                                long total_frames) {
  const auto pipeline_method = parsePipelineMethod(method);
  if (!pipeline_method) throw std::invalid_argument("unknown method '" + method + "'");
  MethodReplayResult r;
  r.method = method;
  r.data_dir = config.out / method / "data";
  r.poses_dir = config.out / method / "poses";
  ProgressBar bar(method, "frames", config.progress);
  const SlamMotConfig method_config = coreConfigFor(*pipeline_method, config.core, "--set");
  SlamMotConfig sensor_frame_config = method_config;
  sensor_frame_config.tracker = withUnknownEgoMotion(method_config.tracker);
  for (const KittiSequenceInput& in : inputs) {
    // Tracking-only without poses runs in the sensor frame: the ego motion is unknown.
    const bool ego_unknown = !full_mode && in.T_world_ego.empty();
    SlamMot pipeline(ego_unknown ? sensor_frame_config : method_config);
    FloodWatch flood("sequence " + in.spec.name, method_config.tracker.window.flood_warning_detections);
    std::vector<std::vector<TrackOutput>> tracks(static_cast<std::size_t>(in.spec.num_frames));
    std::vector<Eigen::Isometry3d> T_world_ego(tracks.size(), Eigen::Isometry3d::Identity());
    for (int f = 0; f < in.spec.num_frames; ++f) {
      throwIfStopped();
      Frame frame;
      frame.index = f;
      frame.stamp_s = f * config.frame_period_s;
      frame.detections = in.detections[static_cast<std::size_t>(f)];
      if (full_mode) frame.points = readVelodyneBin(in.scans[static_cast<std::size_t>(f)]);
      flood.observe(f, frame.detections.size());
      if (full_mode && !in.point_times.empty())
        frame.points.time_offset_s = readPointTimes(in.point_times[static_cast<std::size_t>(f)], frame.points.size());
      const Eigen::Isometry3d given =
          in.T_world_ego.empty() ? Eigen::Isometry3d::Identity() : in.T_world_ego[static_cast<std::size_t>(f)];
      const auto t0 = Clock::now();
      SlamMotFrameResult out = pipeline.process(frame, full_mode ? nullptr : &given);
      r.wall_s += secondsSince(t0);
      r.total.odometry_ms += out.timings.odometry_ms;
      r.total.association_ms += out.timings.association_ms;
      r.total.solve_ms += out.timings.solve_ms;
      r.total.core_ms += out.timings.core_ms;
      T_world_ego[static_cast<std::size_t>(f)] = out.T_world_ego;
      tracks[static_cast<std::size_t>(f)] = std::move(out.tracks);
      ++r.frames;
      bar.update(static_cast<int>(r.frames), static_cast<int>(total_frames));
    }
    writeKittiResultFile(r.data_dir, in.spec.name, tracksToKittiRows(tracks, T_world_ego, in.calib));
    writeKittiPoses(r.poses_dir / (in.spec.name + ".txt"), T_world_ego);
    r.T_world_ego.push_back(std::move(T_world_ego));
  }
  bar.finish();
  return r;
}

}  // namespace

KittiReplayResult runKittiReplay(const KittiReplayConfig& config, std::ostream& log) {
  if (config.methods.empty()) throw std::invalid_argument("no method to replay");
  for (const auto& m : config.methods)
    if (!parsePipelineMethod(m)) throw std::invalid_argument("unknown method '" + m + "'");
  checkCoreSettings(config.core, config.methods, "--set");  // before any input is read
  KittiReplayResult result;
  const auto t_load = Clock::now();
  result.sequences = listKittiSequences(config.inputs);
  const std::vector<KittiSequenceInput> inputs = loadAll(config, result.sequences, result);
  result.load_s = secondsSince(t_load);
  decideMode(config, inputs, result);
  long total_frames = 0;
  for (const auto& s : result.sequences) total_frames += s.num_frames;
  log << "kitti: " << result.sequences.size() << " sequences, " << total_frames << " frames, "
      << result.detections << " detections\n"
      << "kitti: mode: " << result.mode << "\n"
      << "kitti: score calibration " << result.score_calibration << " ("
      << result.score_calibration_note << ")\n";
  for (const std::string& method : config.methods) {
    result.methods.push_back(replayMethod(config, method, inputs, result.full_mode, total_frames));
    MethodReplayResult& m = result.methods.back();
    // Only full mode estimates the ego; tracking-only runs on the given poses (ATE 0 by design).
    if (result.full_mode) m.ate = replayAte(inputs, m.T_world_ego);
    log << "kitti: " << method << ": " << m.frames << " frames in " << m.wall_s << " s ("
        << (m.frames ? 1000.0 * m.wall_s / static_cast<double>(m.frames) : 0.0)
        << " ms/frame), results in " << m.data_dir.string() << "\n";
    if (m.ate)
      log << "kitti: " << method << ": ATE RMSE " << m.ate->rmse_m << " m against "
          << result.ego_source << "\n";
  }
  return result;
}

}  // namespace slammot::eval
