#include "slammot/joint/dynamic_boxes.hpp"

#include <cmath>

#include "slammot/core/se3.hpp"
#include "slammot/tracking/ctrv.hpp"

namespace slammot {

std::vector<Box3> dynamicBoxesSensor(const std::vector<TrackOutput>& tracks, double tracks_stamp_s,
                                     const std::vector<Detection>& detections_sensor,
                                     double stamp_s, const Eigen::Isometry3d& T_world_ego_predicted,
                                     const DynamicBoxOptions& options) {
  std::vector<Box3> out;
  if (options.from_tracks && isValidPose(T_world_ego_predicted)) {
    const Eigen::Isometry3d T_ego_world = T_world_ego_predicted.inverse();
    for (const TrackOutput& t : tracks) {
      if (std::abs(t.speed_mps) < options.min_track_speed_mps) continue;
      CtrvState s;
      s.pose = {t.box_world.center_m.x(), t.box_world.center_m.y(), t.box_world.center_m.z(),
                t.box_world.yaw_rad};
      s.velocity = {t.speed_mps, t.yaw_rate_radps};
      const CtrvState p = predictCtrv(s, stamp_s - tracks_stamp_s);
      Box3 b = t.box_world;
      b.center_m = p.position();
      b.yaw_rad = p.yaw();
      if (b.allFinite()) out.push_back(transformBox(T_ego_world, b));
    }
  }
  if (options.from_detections) {
    for (const Detection& d : detections_sensor) {
      if (d.confidence >= options.min_detection_confidence && d.box_sensor.allFinite())
        out.push_back(d.box_sensor);
    }
  }
  return out;
}

}  // namespace slammot
