#include "eval/kitti/result_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "eval/kitti/calib.hpp"
#include "eval/run_paths.hpp"
#include "slammot/core/conversions.hpp"

namespace slammot::eval {

std::string kittiResultType(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kCar: return "Car";
    case ObjectClass::kVan: return "Van";
    case ObjectClass::kTruck: return "Truck";
    case ObjectClass::kBus: return "Tram";
    case ObjectClass::kPedestrian: return "Pedestrian";
    case ObjectClass::kMotorcycle:
    case ObjectClass::kBicycle:
    case ObjectClass::kCyclist: return "Cyclist";
    case ObjectClass::kUnknown: return "Misc";
  }
  return "Misc";
}

KittiTrackingSequence tracksToKittiRows(
    const std::vector<std::vector<TrackOutput>>& tracks_per_frame,
    const std::vector<Eigen::Isometry3d>& T_world_ego, const KittiCalib& calib,
    const ResultWriterOptions& options) {
  if (!T_world_ego.empty() && T_world_ego.size() != tracks_per_frame.size()) {
    throw std::invalid_argument("tracksToKittiRows: " + std::to_string(T_world_ego.size()) +
                                " ego poses for " + std::to_string(tracks_per_frame.size()) +
                                " frames");
  }
  const Eigen::Affine3d T_rect_velo = rectFromVelo(calib);
  KittiTrackingSequence rows;
  for (std::size_t f = 0; f < tracks_per_frame.size(); ++f) {
    const Eigen::Isometry3d T_ego_world =
        T_world_ego.empty() ? Eigen::Isometry3d::Identity() : T_world_ego[f].inverse();
    for (const TrackOutput& track : tracks_per_frame[f]) {
      if (track.id < 0) throw std::invalid_argument("tracksToKittiRows: negative track id");
      const Box3 box_velo = transformBox(T_ego_world, track.box_world);
      const KittiCameraBox cam = kittiLidarToCamera(box_velo, T_rect_velo);
      const auto box2d = projectBoxToImage(cam, calib.P2, options.image, options.near_plane_m);
      if (!box2d) continue;
      KittiTrackingRow row;
      row.frame = static_cast<int>(f);
      row.track_id = track.id;
      row.type = kittiResultType(track.cls);
      row.truncated = 0;
      row.occluded = 0;
      row.alpha = observationAlpha(cam);
      row.bbox_2d = *box2d;
      row.h = cam.h_m;
      row.w = cam.w_m;
      row.l = cam.l_m;
      row.location = cam.bottom_center_rect_m;
      row.rotation_y = cam.rotation_y_rad;
      row.score = track.score;
      row.has_score = true;
      rows.push_back(row);
    }
  }
  if (options.track_mean_score) useTrackMeanScores(rows);
  return rows;
}

void useTrackMeanScores(KittiTrackingSequence& rows) {
  std::unordered_map<int, std::pair<double, long>> sum_count;
  for (const KittiTrackingRow& r : rows) {
    auto& [sum, count] = sum_count[r.track_id];
    sum += r.score;
    ++count;
  }
  for (KittiTrackingRow& r : rows) {
    const auto& [sum, count] = sum_count.at(r.track_id);
    r.score =
        std::round(sum / static_cast<double>(count) / kTrackScoreQuantum) * kTrackScoreQuantum;
  }
}

std::string formatKittiResultRows(const KittiTrackingSequence& rows) {
  std::string out;
  char buf[512];
  for (const KittiTrackingRow& r : rows) {
    std::snprintf(
        buf, sizeof(buf),
        "%d %d %s %d %d %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n",
        r.frame, r.track_id, r.type.c_str(), r.truncated, r.occluded, r.alpha, r.bbox_2d[0],
        r.bbox_2d[1], r.bbox_2d[2], r.bbox_2d[3], r.h, r.w, r.l, r.location.x(), r.location.y(),
        r.location.z(), r.rotation_y, r.score);
    out += buf;
  }
  return out;
}

void writeKittiResultFile(const std::filesystem::path& dir, const std::string& seq,
                          const KittiTrackingSequence& rows) {
  writeFileAtomic(dir / (seq + ".txt"), formatKittiResultRows(rows));
}

}  // namespace slammot::eval
