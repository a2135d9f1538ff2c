#include "driver/replay/kitti_replay.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "driver/replay/kitti_frame_source.hpp"
#include "driver/replay/replay_trajectories.hpp"
#include "driver/run/progress_bar.hpp"
#include "driver/run/run_loop.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/result_writer.hpp"

namespace slammot::driver {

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
  eval::ScoreCalibration cal = automatic ? eval::parseScoreCalibration("sigmoid")
                                         : eval::parseScoreCalibration(config.score_calibration);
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
      cal = eval::parseScoreCalibration("identity");
      for (auto& in : inputs)
        for (auto& frame : in.detections)
          for (Detection& d : frame) d.confidence = d.raw_score;
    }
    result.score_calibration_note =
        std::string("auto: ") + range +
        (cal.kind == eval::ScoreCalibration::kIdentity ? ", inside [0, 1]: identity"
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
  const std::string times_note = timed ? ", deskewed with their point times" : std::string();
  result.ego_source = summariseEgo(inputs);
  result.mode = result.full_mode
                    ? "full SLAMMOT (LiDAR odometry + joint graph; " + scan_note + times_note + ")"
                    : "tracking-only (" + scan_note + "; ego poses: " + result.ego_source + ")";
}

/// Every method in lockstep over one sequence, each on a fresh pipeline: the loop and runners of
/// `slammot run`, fed by the sequence instead of the simulator.
RunRecord replaySequence(const KittiReplayConfig& config, const KittiSequenceInput& in,
                         bool full_mode, const ProgressFn& progress) {
  // Tracking-only without poses runs in the sensor frame: the ego motion is unknown.
  const bool ego_unknown = !full_mode && in.T_world_ego.empty();
  std::vector<std::unique_ptr<MethodRunner>> runners;
  for (MethodSetup setup : config.methods) {
    if (ego_unknown) setup.config.tracker = withUnknownEgoMotion(setup.config.tracker);
    runners.push_back(makeMethodRunner(setup, !full_mode, "sequence " + in.spec.name));
  }
  auto source = makeKittiFrameSource(in, full_mode, config.frame_period_s);
  auto poses = full_mode ? nullptr : makeGivenPoseStage(in.T_world_ego);
  return runLockstep(*source, poses.get(), runners, 0, progress);
}

/// One method's part of a replayed sequence: its result and pose files, timings and poses.
void addSequence(const KittiSequenceInput& in, const MethodRecord& rec, MethodReplayResult& r) {
  std::vector<Eigen::Isometry3d> T_world_ego;
  for (const StampedPose& p : rec.estimate) T_world_ego.push_back(p.T_world_ego);
  for (const StageTimings& t : rec.timings) {
    r.wall_s += t.core_ms / 1000.0;
    r.total.odometry_ms += t.odometry_ms;
    r.total.association_ms += t.association_ms;
    r.total.solve_ms += t.solve_ms;
    r.total.core_ms += t.core_ms;
  }
  r.frames += static_cast<long>(rec.timings.size());
  writeKittiResultFile(r.data_dir, in.spec.name,
                       tracksToKittiRows(rec.tracks, T_world_ego, in.calib));
  eval::writeKittiPoses(r.poses_dir / (in.spec.name + ".txt"), T_world_ego);
  r.T_world_ego.push_back(std::move(T_world_ego));
}

void replayAll(const KittiReplayConfig& config, const std::vector<KittiSequenceInput>& inputs,
               long total_frames, KittiReplayResult& result) {
  for (const MethodSetup& m : config.methods) {
    MethodReplayResult r;
    r.method = m.name();
    r.data_dir = config.out / r.method / "data";
    r.poses_dir = config.out / r.method / "poses";
    result.methods.push_back(std::move(r));
  }
  ProgressBar bar("kitti", "frames", config.progress);
  int before = 0;
  for (const KittiSequenceInput& in : inputs) {
    const RunRecord record = replaySequence(config, in, result.full_mode, [&](int done, int) {
      bar.update(before + done, static_cast<int>(total_frames));
    });
    for (std::size_t i = 0; i < record.methods.size(); ++i)
      addSequence(in, record.methods[i], result.methods[i]);
    before += static_cast<int>(record.frameCount());
  }
  bar.finish();
}

}  // namespace

KittiReplayResult runKittiReplay(const KittiReplayConfig& config, std::ostream& log) {
  if (config.methods.empty()) throw std::invalid_argument("no method to replay");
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
  replayAll(config, inputs, total_frames, result);
  for (MethodReplayResult& m : result.methods) {
    // Only full mode estimates the ego; tracking-only runs on the given poses (ATE 0 by design).
    if (result.full_mode) m.ate = replayAte(inputs, m.T_world_ego);
    log << "kitti: " << m.method << ": " << m.frames << " frames in " << m.wall_s << " s ("
        << (m.frames ? 1000.0 * m.wall_s / static_cast<double>(m.frames) : 0.0)
        << " ms/frame), results in " << m.data_dir.string() << "\n";
    if (m.ate)
      log << "kitti: " << m.method << ": ATE RMSE " << m.ate->rmse_m << " m against "
          << result.ego_source << "\n";
  }
  return result;
}

}  // namespace slammot::driver
