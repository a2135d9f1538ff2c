#include "slammot/tracking/duplicate_tracks.hpp"

#include <algorithm>
#include <tuple>

#include "slammot/core/iou.hpp"

namespace slammot {
namespace {

/// True when a should yield to b (see duplicateTracks).
bool yields(const Track& a, const Track& b) {
  const bool a_updated = a.misses == 0;
  const bool b_updated = b.misses == 0;
  if (a_updated != b_updated) return !a_updated;
  return std::make_tuple(a.hits, b.id) < std::make_tuple(b.hits, a.id);
}

}  // namespace

std::vector<std::size_t> duplicateTracks(const TrackerConfig& config,
                                         const std::vector<Track>& tracks) {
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
      const Track& ta = tracks[confirmed[a]];
      const Track& tb = tracks[confirmed[b]];
      if (gone[confirmed[a]] || gone[confirmed[b]]) continue;
      if (kittiEvalClass(ta.cls) != kittiEvalClass(tb.cls)) continue;
      // Boxes whose centres are further apart than half their summed diagonals cannot overlap.
      const double reach = 0.5 * (std::hypot(boxes[a].length_m, boxes[a].width_m) +
                                  std::hypot(boxes[b].length_m, boxes[b].width_m));
      if ((boxes[a].center_m - boxes[b].center_m).head<2>().norm() >= reach) continue;
      if (iouBev(boxes[a], boxes[b]) < config.model(ta.cls).duplicate_min_bev_iou) continue;
      gone[yields(ta, tb) ? confirmed[a] : confirmed[b]] = 1;
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (gone[i]) out.push_back(i);
  }
  return out;
}

}  // namespace slammot
