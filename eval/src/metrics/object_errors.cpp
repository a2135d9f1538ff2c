#include "eval/metrics/object_errors.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "slammot/core/angles.hpp"

namespace slammot::eval {
namespace {

struct Errors {
  double lon = 0.0, lat = 0.0, yaw = 0.0;
};

const MotTrackObject* findTrack(const MotFrame& f, int id) {
  for (const auto& t : f.tracks)
    if (t.id == id) return &t;
  return nullptr;
}

// Position error of the track in the GT object's heading frame, and the yaw error (Table 4).
Errors errorsOf(const MotGtObject& gt, const MotTrackObject& tr) {
  const Eigen::Vector3d d = tr.box.center_m - gt.box.center_m;
  const Eigen::Vector3d h = gt.box.heading();
  return {d.x() * h.x() + d.y() * h.y(), -d.x() * h.y() + d.y() * h.x(),
          angleDiff(tr.box.yaw_rad, gt.box.yaw_rad)};
}

}  // namespace

ObjectErrorSummary evaluateObjectErrors(const MotSequence& seq, const SequenceMatches& matches) {
  if (matches.size() != seq.frames.size())
    throw std::invalid_argument("evaluateObjectErrors: " + std::to_string(matches.size()) +
                                " match frames for " + std::to_string(seq.frames.size()) +
                                " frames of sequence '" + seq.name + "'");
  std::map<int, std::map<int, int>> votes;  // gt id -> track id -> frames
  std::map<int, int> present;
  for (std::size_t f = 0; f < seq.frames.size(); ++f) {
    for (const auto& g : seq.frames[f].gt)
      if (!g.ignored) ++present[g.id];
    for (const auto& m : matches[f]) ++votes[m.gt_id][m.track_id];
  }
  std::map<int, int> majority;
  for (const auto& [gid, v] : votes) {
    int best = -1, best_n = 0;
    for (const auto& [tid, n] : v)
      if (n > best_n) {
        best = tid;
        best_n = n;
      }
    majority[gid] = best;
  }
  std::map<int, std::vector<Errors>> errs;
  ObjectErrorSummary out;
  for (std::size_t f = 0; f < seq.frames.size(); ++f)
    for (const auto& m : matches[f]) {
      if (majority[m.gt_id] != m.track_id) continue;
      const MotTrackObject* tr = findTrack(seq.frames[f], m.track_id);
      for (const auto& g : seq.frames[f].gt) {
        if (g.id != m.gt_id || !tr) continue;
        const Errors e = errorsOf(g, *tr);
        errs[m.gt_id].push_back(e);
        out.samples.push_back({static_cast<int>(f), m.gt_id, m.track_id, e.lon, e.lat, e.yaw});
      }
    }
  double lon = 0.0, lat = 0.0, yaw = 0.0, tracked = 0.0;
  long n_all = 0;
  for (const auto& [gid, n_present] : present) {
    ObjectError o;
    o.gt_id = gid;
    o.gt_frames = n_present;
    const auto it = majority.find(gid);
    o.track_id = it == majority.end() ? -1 : it->second;
    const auto& e = errs[gid];
    o.tracked_frames = static_cast<int>(e.size());
    double l2 = 0.0, t2 = 0.0, y2 = 0.0;
    for (const auto& x : e) {
      l2 += x.lon * x.lon;
      t2 += x.lat * x.lat;
      y2 += x.yaw * x.yaw;
    }
    if (!e.empty()) {
      const auto n = static_cast<double>(e.size());
      o.longitudinal_rmse_m = std::sqrt(l2 / n);
      o.lateral_rmse_m = std::sqrt(t2 / n);
      o.yaw_rmse_rad = std::sqrt(y2 / n);
    }
    lon += l2;
    lat += t2;
    yaw += y2;
    n_all += static_cast<long>(e.size());
    tracked += o.tracked_frames;
    out.objects.push_back(o);
  }
  if (n_all > 0) {
    out.longitudinal_rmse_m = std::sqrt(lon / static_cast<double>(n_all));
    out.lateral_rmse_m = std::sqrt(lat / static_cast<double>(n_all));
    out.yaw_rmse_rad = std::sqrt(yaw / static_cast<double>(n_all));
  }
  if (!out.objects.empty())
    out.mean_tracked_frames = tracked / static_cast<double>(out.objects.size());
  return out;
}

}  // namespace slammot::eval
