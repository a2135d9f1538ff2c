#include "driver/run/run_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "slammot/core/object_class.hpp"
#include "slammot/core/se3.hpp"

namespace slammot::driver {
namespace {

/// Appends fields as one CSV row; numbers with up to 6 significant decimals, NaN as empty.
class Row {
 public:
  explicit Row(std::string& out) : out_(out) {}
  ~Row() { out_ += '\n'; }
  Row(const Row&) = delete;
  Row& operator=(const Row&) = delete;
  Row& s(const std::string& v) {
    sep();
    out_ += csvField(v);
    return *this;
  }
  Row& i(long long v) {
    sep();
    out_ += std::to_string(v);
    return *this;
  }
  Row& d(double v) {
    sep();
    if (std::isfinite(v)) {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.6g", v);
      out_ += buf;
    }
    return *this;
  }
  /// x, y, z, length, width, height, yaw of a box.
  Row& box(const Box3& b) {
    return d(b.center_m.x())
        .d(b.center_m.y())
        .d(b.center_m.z())
        .d(b.length_m)
        .d(b.width_m)
        .d(b.height_m)
        .d(b.yaw_rad);
  }

 private:
  void sep() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  std::string& out_;
  bool first_ = true;
};

std::string metricsCsv(const RunEvaluation& eval) {
  std::string out =
      "method,mota,motp,hota,deta,assa,idsw,frag,recall,precision,ate_rmse,ate_mean,id_recovery,"
      "odometry_ms,association_ms,solve_ms,core_ms,sim_ms\n";
  for (const auto& me : eval.methods) {
    const auto& s = me.scores;
    Row(out)
        .s(s.method)
        .d(s.mota)
        .d(s.motp)
        .d(s.hota)
        .d(s.deta)
        .d(s.assa)
        .i(s.idsw)
        .i(s.frag)
        .d(s.recall)
        .d(s.precision)
        .d(s.ate_rmse)
        .d(s.ate_mean)
        .d(s.pooledIdRecovery())
        .d(s.timing.odometry_ms)
        .d(s.timing.association_ms)
        .d(s.timing.solve_ms)
        .d(s.timing.core_ms)
        .d(s.timing.sim_ms);
  }
  return out;
}

std::string recoveryCsv(const RunEvaluation& eval) {
  std::string out = "method,gap_frames,gaps,recovered\n";
  for (const auto& me : eval.methods)
    for (const auto& [k, rate] : me.scores.id_recovery) {
      const auto it = me.scores.id_recovery_gaps.find(k);
      Row(out)
          .s(me.scores.method)
          .i(k)
          .i(it == me.scores.id_recovery_gaps.end() ? 0 : it->second)
          .d(rate);
    }
  return out;
}

std::string egoErrorCsv(const RunRecord& run) {
  std::string out =
      "method,frame,stamp_s,gt_x,gt_y,gt_z,gt_yaw,est_x,est_y,est_z,est_yaw,trans_err_m,"
      "yaw_err_rad\n";
  for (const auto& m : run.methods) {
    const Eigen::Isometry3d align = knownStartAlignment(run, m);
    const std::size_t n = std::min(m.estimate.size(), run.stream.gt.size());
    for (std::size_t f = 0; f < n; ++f) {
      const auto& gt = run.stream.gt[f];
      const Eigen::Isometry3d est = align * m.estimate[f].T_world_ego;
      const Eigen::Vector3d g = gt.T_world_ego.translation(), e = est.translation();
      Row(out)
          .s(m.method)
          .i(gt.index)
          .d(gt.stamp_s)
          .d(g.x())
          .d(g.y())
          .d(g.z())
          .d(yawOf(gt.T_world_ego))
          .d(e.x())
          .d(e.y())
          .d(e.z())
          .d(yawOf(est))
          .d((e - g).norm())
          .d(rotationAngle(gt.T_world_ego.inverse() * est));
    }
  }
  return out;
}

std::string tracksCsv(const RunRecord& run) {
  std::string out =
      "method,frame,stamp_s,track_id,class,x,y,z,length,width,height,yaw,speed_mps,confidence,"
      "updated\n";
  for (const auto& m : run.methods) {
    const Eigen::Isometry3d align = knownStartAlignment(run, m);
    const std::size_t n = std::min(m.tracks.size(), run.stream.gt.size());
    for (std::size_t f = 0; f < n; ++f)
      for (const auto& t : m.tracks[f]) {
        const Box3 b = transformBox(align, t.box_world);
        Row(out)
            .s(m.method)
            .i(run.stream.gt[f].index)
            .d(run.stream.gt[f].stamp_s)
            .i(t.id)
            .s(std::string(toString(t.cls)))
            .box(b)
            .d(t.speed_mps)
            .d(t.confidence)
            .i(t.updated ? 1 : 0);
      }
  }
  return out;
}

bool contains(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

std::string gtObjectsCsv(const RunRecord& run, const RunEvaluation& eval) {
  std::string out =
      "frame,stamp_s,gt_id,class,x,y,z,length,width,height,yaw,points,visible_fraction,detected,"
      "ignored\n";
  for (std::size_t f = 0; f < run.stream.gt.size(); ++f) {
    const auto& gt = run.stream.gt[f];
    for (const auto& o : gt.objects) {
      const Box3& b = o.box_world;
      const bool det = f < eval.detected.size() && contains(eval.detected[f], o.id);
      Row(out)
          .i(gt.index)
          .d(gt.stamp_s)
          .i(o.id)
          .s(std::string(toString(o.cls)))
          .box(b)
          .i(o.points_on_object)
          .d(o.visible_fraction)
          .i(det ? 1 : 0)
          .i(o.ignored ? 1 : 0);
    }
  }
  return out;
}

// One row per (method, frame, GT object present in that frame and not ignored).
std::string timelineCsv(const RunRecord& run, const RunEvaluation& eval) {
  std::string out = "method,frame,gt_id,track_id,detected\n";
  for (std::size_t m = 0; m < run.methods.size() && m < eval.methods.size(); ++m) {
    const auto& matches = eval.methods[m].matches;
    for (std::size_t f = 0; f < run.stream.gt.size(); ++f) {
      const auto& gt = run.stream.gt[f];
      for (const auto& o : gt.objects) {
        if (o.ignored) continue;
        int track = -1;
        if (f < matches.size())
          for (const auto& [g, t] : matches[f])
            if (g == o.id) track = t;
        const bool det = f < eval.detected.size() && contains(eval.detected[f], o.id);
        Row(out).s(run.methods[m].method).i(gt.index).i(o.id).i(track).i(det ? 1 : 0);
      }
    }
  }
  return out;
}

std::string timingCsv(const RunRecord& run) {
  std::string out = "method,frame,odometry_ms,association_ms,solve_ms,core_ms,sim_ms\n";
  for (const auto& m : run.methods)
    for (std::size_t f = 0; f < m.timings.size() && f < run.stream.gt.size(); ++f) {
      const auto& t = m.timings[f];
      Row(out)
          .s(m.method)
          .i(run.stream.gt[f].index)
          .d(t.odometry_ms)
          .d(t.association_ms)
          .d(t.solve_ms)
          .d(t.core_ms)
          .d(f < run.stream.sim_ms.size() ? run.stream.sim_ms[f] : 0.0);
    }
  return out;
}

std::string objectErrorsCsv(const RunEvaluation& eval) {
  std::string out =
      "method,gt_id,track_id,gt_frames,tracked_frames,longitudinal_rmse_m,lateral_rmse_m,"
      "yaw_rmse_rad\n";
  for (const auto& me : eval.methods)
    for (const auto& o : me.object_errors)
      Row(out)
          .s(me.scores.method)
          .i(o.gt_id)
          .i(o.track_id)
          .i(o.gt_frames)
          .i(o.tracked_frames)
          .d(o.longitudinal_rmse_m)
          .d(o.lateral_rmse_m)
          .d(o.yaw_rmse_rad);
  return out;
}

// One row per frame in which a GT object is matched to its majority track (object_errors.csv's
// RMSEs average these).
std::string objectErrorFramesCsv(const RunRecord& run, const RunEvaluation& eval) {
  std::string out =
      "method,frame,stamp_s,gt_id,track_id,longitudinal_err_m,lateral_err_m,yaw_err_rad\n";
  for (const auto& me : eval.methods)
    for (const auto& e : me.object_error_samples) {
      const auto& gt = run.stream.gt.at(static_cast<std::size_t>(e.frame));
      Row(out)
          .s(me.scores.method)
          .i(gt.index)
          .d(gt.stamp_s)
          .i(e.gt_id)
          .i(e.track_id)
          .d(e.longitudinal_m)
          .d(e.lateral_m)
          .d(e.yaw_rad);
    }
  return out;
}

}  // namespace

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::map<std::string, std::string> runTables(const RunRecord& run, const RunEvaluation& eval) {
  return {{"metrics.csv", metricsCsv(eval)},
          {"id_recovery.csv", recoveryCsv(eval)},
          {"ego_error.csv", egoErrorCsv(run)},
          {"tracks.csv", tracksCsv(run)},
          {"gt_objects.csv", gtObjectsCsv(run, eval)},
          {"id_timeline.csv", timelineCsv(run, eval)},
          {"timing.csv", timingCsv(run)},
          {"object_errors.csv", objectErrorsCsv(eval)},
          {"object_error_frames.csv", objectErrorFramesCsv(run, eval)}};
}

}  // namespace slammot::driver
