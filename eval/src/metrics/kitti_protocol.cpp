#include "eval/metrics/kitti_protocol.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace slammot::eval {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view neighbourOf(KittiClass cls) {
  switch (cls) {
    case KittiClass::kCar: return "van";
    case KittiClass::kPedestrian: return "person_sitting";
    case KittiClass::kCyclist: return "";
  }
  return "";
}

// Fraction of `box` (left, top, right, bottom) inside `region`.
double overlapOfBox(const Eigen::Vector4d& box, const Eigen::Vector4d& region) {
  const double w = std::min(box[2], region[2]) - std::max(box[0], region[0]);
  const double h = std::min(box[3], region[3]) - std::max(box[1], region[1]);
  if (w <= 0.0 || h <= 0.0) return 0.0;
  const double area = (box[2] - box[0]) * (box[3] - box[1]);
  return area > 0.0 ? w * h / area : 0.0;
}

}  // namespace

std::string_view toString(KittiClass cls) {
  switch (cls) {
    case KittiClass::kCar: return "car";
    case KittiClass::kPedestrian: return "pedestrian";
    case KittiClass::kCyclist: return "cyclist";
  }
  return "car";
}

std::optional<KittiClass> parseKittiClass(std::string_view name) {
  const std::string n = lower(name);
  if (n == "car") return KittiClass::kCar;
  if (n == "pedestrian") return KittiClass::kPedestrian;
  if (n == "cyclist") return KittiClass::kCyclist;
  return std::nullopt;
}

Box3 kittiRowToCameraBox(const KittiTrackingRow& row) {
  Box3 box;
  box.center_m = {row.location.x(), row.location.z(), -row.location.y() + 0.5 * row.h};
  box.length_m = row.l;
  box.width_m = row.w;
  box.height_m = row.h;
  box.yaw_rad = -row.rotation_y;
  return box;
}

MotSequence buildKittiSequence(const std::string& name, const KittiTrackingSequence& gt_rows,
                               const KittiTrackingSequence& result_rows, int num_frames,
                               const KittiProtocolConfig& cfg) {
  const std::string own(toString(cfg.cls));
  const std::string neighbour(neighbourOf(cfg.cls));
  auto isNeighbour = [&](const std::string& t) { return !neighbour.empty() && t == neighbour; };
  int n = num_frames;
  for (const auto& r : gt_rows) n = std::max(n, r.frame + 1);
  for (const auto& r : result_rows) n = std::max(n, r.frame + 1);

  MotSequence seq;
  seq.name = name;
  seq.frames.resize(static_cast<std::size_t>(n));
  std::vector<std::vector<Eigen::Vector4d>> dontcare(static_cast<std::size_t>(n));
  for (const auto& r : gt_rows) {
    const std::string type = lower(r.type);
    if (type == "dontcare") {
      dontcare[r.frame].push_back(r.bbox_2d);
      continue;
    }
    if (r.track_id < 0 || (type != own && !isNeighbour(type))) continue;
    MotGtObject g;
    g.id = r.track_id;
    g.box = kittiRowToCameraBox(r);
    g.ignored =
        isNeighbour(type) || r.occluded > cfg.max_occlusion || r.truncated > cfg.max_truncation;
    seq.frames[r.frame].gt.push_back(g);
  }
  const bool load_neighbours = cfg.protocol == ClearMotProtocol::kKittiDevkit;
  for (const auto& r : result_rows) {
    const std::string type = lower(r.type);
    if (r.track_id < 0 || (type != own && !(load_neighbours && isNeighbour(type)))) continue;
    MotTrackObject t;
    t.id = r.track_id;
    t.box = kittiRowToCameraBox(r);
    t.score = r.has_score ? r.score : -1.0;
    const double height_px = std::abs(r.bbox_2d[3] - r.bbox_2d[1]);
    // TrackEval compares with a float epsilon; the devkit without. Same on real data.
    const double tol =
        cfg.protocol == ClearMotProtocol::kTrackEval ? std::numeric_limits<double>::epsilon() : 0.0;
    t.ignorable =
        isNeighbour(type) || (cfg.min_height_filter && height_px <= cfg.min_height_px + tol);
    for (const auto& region : dontcare[r.frame])
      if (overlapOfBox(r.bbox_2d, region) > cfg.dontcare_min_overlap + tol) t.ignorable = true;
    seq.frames[r.frame].tracks.push_back(t);
  }
  computeSimilarities(seq, cfg.similarity);
  return seq;
}

}  // namespace slammot::eval
