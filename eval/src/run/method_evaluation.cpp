#include "eval/run/method_evaluation.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/hota.hpp"
#include "eval/metrics/id_recovery.hpp"
#include "eval/metrics/mot_sequence.hpp"
#include "eval/metrics/object_errors.hpp"
#include "eval/metrics/trajectory_error.hpp"
#include "slammot/core/iou.hpp"

namespace slammot::eval {
namespace {

bool gtIgnored(const GroundTruthObject& o, const Box3& box_sensor, const EvalSettings& s) {
  return o.ignored || o.points_on_object < s.min_points_on_object ||
         box_sensor.center_m.head<2>().norm() > s.max_range_m;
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

/// The method's tracks and the GT in the sensor frame of each frame (KITTI devkit convention).
MotSequence motSequence(const RunRecord& run, const MethodRecord& m, const EvalSettings& s) {
  MotSequence seq;
  seq.name = run.stream.scenario + "/" + m.method;
  const std::size_t n = std::min(run.stream.gt.size(), m.tracks.size());
  seq.frames.resize(n);
  for (std::size_t f = 0; f < n; ++f) {
    const auto& gt = run.stream.gt[f];
    const Eigen::Isometry3d T_ego_world = gt.T_world_ego.inverse();
    for (const auto& o : gt.objects) {
      const Box3 b = transformBox(T_ego_world, o.box_world);
      seq.frames[f].gt.push_back({o.id, b, gtIgnored(o, b, s)});
    }
    const Eigen::Isometry3d T_ego_est = m.estimate[f].T_world_ego.inverse();
    for (const auto& t : m.tracks[f]) {
      const Box3 b = transformBox(T_ego_est, t.box_world);
      seq.frames[f].tracks.push_back(
          {t.id, b, t.score, b.center_m.head<2>().norm() > s.max_range_m});
    }
  }
  computeSimilarities(seq, s.similarity);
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

}  // namespace

RunEvaluation evaluateRun(const RunRecord& run, const EvalSettings& settings) {
  RunEvaluation out;
  out.detected = detectedIds(run.stream, settings);
  // Frames (sequence positions) in which each GT object was present but not detected.
  std::map<int, std::vector<int>> undetected;
  for (std::size_t f = 0; f < run.stream.gt.size(); ++f)
    for (const auto& o : run.stream.gt[f].objects)
      if (std::find(out.detected[f].begin(), out.detected[f].end(), o.id) == out.detected[f].end())
        undetected[o.id].push_back(static_cast<int>(f));

  Trajectory gt_traj;
  for (const auto& g : run.stream.gt) gt_traj.push_back({g.stamp_s, g.T_world_ego});

  for (const auto& m : run.methods) {
    MethodEvaluation me;
    MethodScores& s = me.scores;
    s.method = m.method;
    const MotSequence seq = motSequence(run, m, settings);

    ClearMotConfig clear_cfg;
    clear_cfg.protocol = ClearMotProtocol::kTrackEval;
    clear_cfg.threshold = settings.iou_threshold;
    clear_cfg.ignore_match_threshold = settings.iou_threshold;
    SequenceMatches matches;
    const ClearMotResult clear = evaluateClearMot(seq, clear_cfg, &matches);
    s.mota = clear.mota;
    s.motp = clear.motp;
    s.idsw = static_cast<int>(clear.idsw);
    s.frag = static_cast<int>(clear.frag);
    s.recall = clear.recall;
    s.precision = clear.precision;
    me.matches.resize(matches.size());
    for (std::size_t f = 0; f < matches.size(); ++f)
      for (const auto& fm : matches[f]) me.matches[f].emplace_back(fm.gt_id, fm.track_id);

    HotaConfig hota_cfg;
    hota_cfg.ignore_match_threshold = settings.iou_threshold;
    const HotaResult hota = evaluateHota(seq, hota_cfg);
    s.hota = hota.hota_mean;
    s.deta = hota.deta_mean;
    s.assa = hota.assa_mean;

    if (!m.estimate.empty() && m.estimate.size() == gt_traj.size()) {
      const AteResult ate =
          absoluteTrajectoryError(gt_traj, m.estimate, knownStartAlignment(run, m));
      s.ate_rmse = ate.rmse_m;
      s.ate_mean = ate.mean_m;
    }

    const IdRecoveryResult recovery = evaluateIdRecovery(seq, matches, undetected);
    for (const auto& [k, count] : recovery.by_gap) {
      if (k > settings.max_recovery_gap || count.gaps == 0) continue;
      s.id_recovery[k] = count.rate();
      s.id_recovery_gaps[k] = count.gaps;
    }
    ObjectErrorSummary object_errors = evaluateObjectErrors(seq, matches);
    me.object_errors = std::move(object_errors.objects);
    me.object_error_samples = std::move(object_errors.samples);
    s.timing = meanTimings(run.stream, m);
    out.methods.push_back(std::move(me));
  }
  return out;
}

}  // namespace slammot::eval
