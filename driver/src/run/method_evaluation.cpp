#include "driver/run/method_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/hota.hpp"
#include "eval/metrics/id_recovery.hpp"
#include "eval/metrics/mot_sequence.hpp"
#include "eval/metrics/object_errors.hpp"
#include "eval/metrics/trajectory_error.hpp"
#include "slammot/core/iou.hpp"
#include "slammot/joint/ego_covariance.hpp"

namespace slammot::driver {
namespace {

/// Outside the scored range or field of view (a box there is ignored / ignorable).
bool outsideScoredView(const Box3& box_sensor, const EvalSettings& s) {
  const Eigen::Vector3d& c = box_sensor.center_m;
  if (c.head<2>().norm() > s.max_range_m) return true;
  if (s.view_fov_deg >= 360.0) return false;
  constexpr double kDegPerRad = 57.29577951308232;
  return std::atan2(std::abs(c.y()), c.x()) * kDegPerRad > 0.5 * s.view_fov_deg;
}

bool gtIgnored(const GroundTruthObject& o, const Box3& box_sensor, const EvalSettings& s) {
  return o.ignored || o.points_on_object < s.min_points_on_object ||
         outsideScoredView(box_sensor, s);
}

/// The GT ids the detector reported per frame: from the source's ids when it gave them, else by
/// BEV IoU of each GT box with the best detection.
DetectedIds detectedIds(const StreamRecord& stream, const EvalSettings& s) {
  DetectedIds out(stream.gt.size());
  for (std::size_t f = 0; f < stream.gt.size(); ++f) {
    const auto& dets = stream.detections[f];
    const bool known = f < stream.detection_source_ids.size() &&
                       stream.detection_source_ids[f].size() == dets.size();
    if (known) {
      for (const int id : stream.detection_source_ids[f])
        if (id >= 0) out[f].push_back(id);
      continue;
    }
    const Eigen::Isometry3d T_ego_world = stream.gt[f].T_world_ego.inverse();
    for (const auto& o : stream.gt[f].objects) {
      const Box3 b = transformBox(T_ego_world, o.box_world);
      for (const auto& d : dets)
        if (iouBev(b, d.box_sensor) >= s.detected_iou) {
          out[f].push_back(o.id);
          break;
        }
    }
  }
  return out;
}

/// Whether an object of class `cls` is scored: every class when `only` is empty, else the
/// objects whose KITTI evaluation class is `only` (van, truck, bus count as car).
bool inClass(ObjectClass cls, std::optional<ObjectClass> only) {
  return !only || kittiEvalClass(cls) == *only;
}

/// The method's tracks and the GT in the sensor frame of each frame (KITTI devkit convention),
/// restricted to one evaluation class when `only` is given.
eval::MotSequence motSequence(const RunRecord& run, const MethodRecord& m, const EvalSettings& s,
                              std::optional<ObjectClass> only) {
  eval::MotSequence seq;
  seq.name = run.stream.scenario + "/" + m.method;
  const std::size_t n = std::min(run.stream.gt.size(), m.tracks.size());
  seq.frames.resize(n);
  for (std::size_t f = 0; f < n; ++f) {
    const auto& gt = run.stream.gt[f];
    const Eigen::Isometry3d T_ego_world = gt.T_world_ego.inverse();
    for (const auto& o : gt.objects) {
      if (!inClass(o.cls, only)) continue;
      const Box3 b = transformBox(T_ego_world, o.box_world);
      seq.frames[f].gt.push_back({o.id, b, gtIgnored(o, b, s)});
    }
    const Eigen::Isometry3d T_ego_est = m.estimate[f].T_world_ego.inverse();
    for (const auto& t : m.tracks[f]) {
      if (!inClass(t.cls, only)) continue;
      const Box3 b = transformBox(T_ego_est, t.box_world);
      seq.frames[f].tracks.push_back({t.id, b, t.score, outsideScoredView(b, s)});
    }
  }
  eval::computeSimilarities(seq, s.similarity);
  return seq;
}

TimingSummary meanTimings(const StreamRecord& stream, const MethodRecord& m) {
  TimingSummary t;
  const double n = std::max<std::size_t>(1, m.timings.size());
  for (const auto& s : m.timings) {
    t.odometry_ms += s.odometry_ms / n;
    t.association_ms += s.association_ms / n;
    t.solve_ms += s.solve_ms / n;
    t.core_ms += s.core_ms / n;
  }
  if (!stream.sim_ms.empty())
    t.sim_ms = std::accumulate(stream.sim_ms.begin(), stream.sim_ms.end(), 0.0) /
               static_cast<double>(stream.sim_ms.size());
  return t;
}

/// Mean NEES of the method's ego pose at its due keyframes (frame 0 excepted) against the ground
/// truth, both in the method's world (the ground truth brought there by the known-start
/// alignment, as for the ATE).
void egoNeesScores(const RunRecord& run, const MethodRecord& m, MethodScores* s) {
  if (m.ego_covariances.empty()) return;
  const Eigen::Isometry3d T_method_gt = knownStartAlignment(run, m).inverse();
  double sum = 0.0;
  int n = 0;
  for (const auto& [i, P] : m.ego_covariances) {
    // Frame 0 is where the known-start alignment puts the estimate on the ground truth: its error
    // is zero by construction, not an estimate's, and would pull the mean towards 0.
    if (i == 0 || i >= run.stream.gt.size() || i >= m.estimate.size()) continue;
    const double nees =
        egoNees(m.estimate[i].T_world_ego, T_method_gt * run.stream.gt[i].T_world_ego, P);
    if (!std::isfinite(nees)) continue;
    sum += nees;
    ++n;
  }
  if (n == 0) return;
  s->ego_nees_mean = sum / n;
  s->ego_nees_samples = n;
  const auto band = chiSquareMeanBand(n);
  s->ego_nees_band_low = band.first;
  s->ego_nees_band_high = band.second;
}

/// Whether any frame has a scored (not ignored) GT object.
bool anyScoredGt(const eval::MotSequence& seq) {
  for (const auto& f : seq.frames)
    for (const auto& g : f.gt)
      if (!g.ignored) return true;
  return false;
}

/// What every method's scoring shares: the frames each GT object went undetected and the GT
/// ego trajectory.
struct RunContext {
  const RunRecord& run;
  const EvalSettings& settings;
  std::map<int, std::vector<int>> undetected;
  Trajectory gt_traj;
};

/// CLEAR MOT, HOTA, ATE and ID recovery of one method on the objects of `only` (all when empty);
/// `matches` gets the CLEAR MOT assignment behind them.
MethodScores scoreMethod(const RunContext& ctx, const MethodRecord& m,
                         std::optional<ObjectClass> only, eval::MotSequence& seq,
                         eval::SequenceMatches& matches) {
  const EvalSettings& settings = ctx.settings;
  MethodScores s;
  s.method = m.method;
  seq = motSequence(ctx.run, m, settings, only);

  eval::ClearMotConfig clear_cfg;
  clear_cfg.protocol = eval::ClearMotProtocol::kTrackEval;
  clear_cfg.threshold = settings.iou_threshold;
  clear_cfg.ignore_match_threshold = settings.iou_threshold;
  const eval::ClearMotResult clear = eval::evaluateClearMot(seq, clear_cfg, &matches);
  s.mota = clear.mota;
  s.motp = clear.motp;
  s.idsw = static_cast<int>(clear.idsw);
  s.frag = static_cast<int>(clear.frag);
  s.num_gt = clear.num_gt;
  s.tp = clear.tp;
  s.fp = clear.fp;
  s.fn = clear.fn;
  s.recall = clear.recall;
  s.precision = clear.precision;

  eval::HotaConfig hota_cfg;
  hota_cfg.ignore_match_threshold = settings.iou_threshold;
  const eval::HotaResult hota = eval::evaluateHota(seq, hota_cfg);
  s.hota = hota.hota_mean;
  s.deta = hota.deta_mean;
  s.assa = hota.assa_mean;

  if (!m.estimate.empty() && m.estimate.size() == ctx.gt_traj.size()) {
    const eval::AteResult ate =
        eval::absoluteTrajectoryError(ctx.gt_traj, m.estimate, knownStartAlignment(ctx.run, m));
    s.ate_rmse = ate.rmse_m;
    s.ate_mean = ate.mean_m;
    egoNeesScores(ctx.run, m, &s);
  }

  const eval::IdRecoveryResult recovery = eval::evaluateIdRecovery(seq, matches, ctx.undetected);
  for (const auto& [k, count] : recovery.by_gap) {
    if (k > settings.max_recovery_gap || count.gaps == 0) continue;
    s.id_recovery[k] = count.rate();
    s.id_recovery_gaps[k] = count.gaps;
  }
  s.timing = meanTimings(ctx.run.stream, m);
  if (only && !anyScoredGt(seq)) {
    // No object of the class to track: CLEAR MOT would divide by one and call the class's false
    // tracks a MOTA; the class has no figures instead (null in results.json).
    s.mota = s.motp = s.hota = s.deta = s.assa = s.recall = s.precision = MethodScores::kNaN;
  }
  return s;
}

}  // namespace

RunEvaluation evaluateRun(const RunRecord& run, const EvalSettings& settings) {
  RunEvaluation out;
  out.detected = detectedIds(run.stream, settings);
  RunContext ctx{run, settings, {}, {}};
  // Frames (sequence positions) in which each GT object was present but not detected.
  for (std::size_t f = 0; f < run.stream.gt.size(); ++f)
    for (const auto& o : run.stream.gt[f].objects)
      if (std::find(out.detected[f].begin(), out.detected[f].end(), o.id) == out.detected[f].end())
        ctx.undetected[o.id].push_back(static_cast<int>(f));
  for (const auto& g : run.stream.gt) ctx.gt_traj.push_back({g.stamp_s, g.T_world_ego});

  for (const auto& m : run.methods) {
    MethodEvaluation me;
    eval::MotSequence seq;
    eval::SequenceMatches matches;
    me.scores = scoreMethod(ctx, m, std::nullopt, seq, matches);
    me.matches.resize(matches.size());
    for (std::size_t f = 0; f < matches.size(); ++f)
      for (const auto& fm : matches[f]) me.matches[f].emplace_back(fm.gt_id, fm.track_id);
    eval::ObjectErrorSummary object_errors = eval::evaluateObjectErrors(seq, matches);
    me.object_errors = std::move(object_errors.objects);
    me.object_error_samples = std::move(object_errors.samples);
    for (const ObjectClass c :
         {ObjectClass::kCar, ObjectClass::kPedestrian, ObjectClass::kCyclist}) {
      eval::MotSequence class_seq;
      eval::SequenceMatches class_matches;
      me.scores.classes.push_back(
          {std::string(toString(c)), scoreMethod(ctx, m, c, class_seq, class_matches)});
    }
    out.methods.push_back(std::move(me));
  }
  return out;
}

}  // namespace slammot::driver
