#include "slammot/tracking/duplicate_tracks.hpp"

#include <cmath>
#include <tuple>

#include "slammot/core/iou.hpp"

namespace slammot {
namespace {

/// True when a is the established track of the pair.
bool established(const Track& a, const Track& b) {
  return std::make_tuple(a.hits, -a.id) > std::make_tuple(b.hits, -b.id);
}

/// `keep` absorbs `gone`: its hits and score sums, and, when `gone` holds the object this frame
/// and `keep` only predicted it, the state of `gone`.
void absorb(Track& keep, const Track& gone) {
  if (gone.misses == 0 && keep.misses > 0) {
    keep.nodes = gone.nodes;
    keep.size_m = gone.size_m;
    keep.c_pre = gone.c_pre;
    keep.c_hat = gone.c_hat;
    keep.last_det_confidence = gone.last_det_confidence;
    keep.last_det_raw_score = gone.last_det_raw_score;
    keep.last_update_stamp_s = gone.last_update_stamp_s;
    keep.last_update_pose = gone.last_update_pose;
    keep.last_update_speed_mps = gone.last_update_speed_mps;
    keep.P_post_world = gone.P_post_world;
    keep.misses = 0;
    keep.velocity_initialised = true;
  }
  keep.hits += gone.hits;
  keep.confidence_sum += gone.confidence_sum;
  keep.raw_score_sum += gone.raw_score_sum;
}

bool overlaps(const TrackerConfig& config, const Track& a, const Box3& ba, const Box3& bb) {
  // Boxes whose centres are further apart than half their summed diagonals cannot overlap.
  const double reach =
      0.5 * (std::hypot(ba.length_m, ba.width_m) + std::hypot(bb.length_m, bb.width_m));
  if ((ba.center_m - bb.center_m).head<2>().norm() >= reach) return false;
  return iouBev(ba, bb) >= config.model(a.cls).duplicate_min_bev_iou;
}

}  // namespace

std::vector<std::size_t> mergeDuplicateTracks(const TrackerConfig& config,
                                              std::vector<Track>& tracks) {
  std::vector<std::size_t> confirmed;
  std::vector<Box3> boxes;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (!tracks[i].confirmed || tracks[i].nodes.empty()) continue;
    if (config.model(tracks[i].cls).duplicate_min_bev_iou <= 0.0) continue;
    confirmed.push_back(i);
    boxes.push_back(tracks[i].boxWorld());
  }
  std::vector<char> gone(tracks.size(), 0);
  for (std::size_t a = 0; a < confirmed.size(); ++a) {
    for (std::size_t b = a + 1; b < confirmed.size(); ++b) {
      Track& ta = tracks[confirmed[a]];
      Track& tb = tracks[confirmed[b]];
      if (gone[confirmed[a]] || gone[confirmed[b]]) continue;
      if (kittiEvalClass(ta.cls) != kittiEvalClass(tb.cls)) continue;
      if (!overlaps(config, ta, boxes[a], boxes[b])) continue;
      const bool keep_a = established(ta, tb);
      absorb(keep_a ? ta : tb, keep_a ? tb : ta);
      gone[keep_a ? confirmed[b] : confirmed[a]] = 1;
      if (keep_a)
        boxes[a] = ta.boxWorld();
      else
        boxes[b] = tb.boxWorld();
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (gone[i]) out.push_back(i);
  }
  return out;
}

}  // namespace slammot
