#include "sim/simulation.hpp"

#include <chrono>
#include <cmath>

#include "../lidar/ray_noise.hpp"
#include "person_extent.hpp"
#include "sim/lidar/visibility.hpp"
#include "slammot/core/angles.hpp"
#include "slammot/core/se3.hpp"
#include "slammot/core/stopwatch.hpp"

namespace slammot::sim {
namespace {

constexpr double kStep_s = 0.1;
constexpr double kMaxEgoWait_s = 300.0;

}  // namespace

Eigen::Isometry3d lidarPoseOf(const VehicleState& ego, const LidarConfig& sensor) {
  const Box3 box = sumoToBox(ego.pose);
  const Eigen::Vector3d c = box.center_m + sensor.mount_forward_m * box.heading();
  const double slope_rad = ego.pose.slope_deg * 3.14159265358979323846 / 180.0;
  // Nose up (positive slope) is a negative rotation about the y (left) axis.
  return poseFromXyzRpy(c.x(), c.y(), box.center_m.z() - 0.5 * box.height_m + sensor.mount_height_m,
                        0.0, -slope_rad, box.yaw_rad);
}

SimulatedRun::SimulatedRun(const Scenario& scenario)
    : scenario_(scenario),
      traffic_(std::make_unique<SumoTraffic>(scenario)),
      scene_(scenario.world),
      scanner_(scenario.sensor) {
  for (const ParkedVehicle& p : scenario_.parked) objectId(p.name);
  traffic_->waitForEgo(kMaxEgoWait_s);
  prev_ = traffic_->snapshot();
}

SimulatedRun::~SimulatedRun() = default;

int SimulatedRun::frameCount() const {
  return static_cast<int>(std::lround(scenario_.duration_s / kStep_s));
}

int SimulatedRun::objectId(const std::string& name) {
  auto [it, inserted] = ids_.emplace(name, static_cast<int>(ids_.size()));
  (void)inserted;
  return it->second;
}

bool SimulatedRun::next(SimFrame& out) {
  if (done_ || frames_ >= frameCount() || !prev_.ego) {
    done_ = true;
    return false;
  }
  auto t = std::chrono::steady_clock::now();
  traffic_->step();
  TrafficSnapshot cur = traffic_->snapshot();
  out.timings.sumo_ms = msSince(t);
  if (!cur.ego) {  // the ego arrived during this step: no complete sweep left
    done_ = true;
    return false;
  }

  t = std::chrono::steady_clock::now();
  const LidarConfig& sensor = scenario_.sensor;
  const Eigen::Isometry3d T_world_lidar0 = lidarPoseOf(*prev_.ego, sensor);
  const Eigen::Isometry3d T_world_lidar1 = lidarPoseOf(*cur.ego, sensor);
  struct Meta {
    std::string name;
    ObjectClass cls;
    double speed_mps, yaw_rate_radps;
    bool parked;
    Box3 label;  ///< The ground-truth box at sweep start (a person's: wider than its body).
  };
  std::vector<SceneObject> objects;
  std::vector<Meta> meta;
  for (const ParkedVehicle& p : scenario_.parked) {
    objects.push_back({objectId(p.name), p.box_world, p.box_world});
    meta.push_back({p.name, p.cls, 0.0, 0.0, true, p.box_world});
  }
  std::size_t j = 0;  // both snapshots are sorted by id
  for (const VehicleState& v : prev_.others) {
    while (j < cur.others.size() && cur.others[j].sumo_id < v.sumo_id) ++j;
    Box3 box0 = sumoToBox(v.pose), label = box0;
    const bool moved_on = j < cur.others.size() && cur.others[j].sumo_id == v.sumo_id;
    Box3 box1 = moved_on ? sumoToBox(cur.others[j].pose) : box0;
    if (v.cls == ObjectClass::kPedestrian) {  // the body is cast, the annotator's box labelled
      const PersonBoxes b0 = personBoxes(box0, v.sumo_id, scenario_.seed);
      box0 = b0.body;
      label = b0.label;
      box1 = personBoxes(box1, v.sumo_id, scenario_.seed).body;
    }
    objects.push_back({objectId(v.sumo_id), box0, box1});
    meta.push_back({v.sumo_id, v.cls, v.speed_mps, angleDiff(box1.yaw_rad, box0.yaw_rad) / kStep_s,
                    v.parked, label});
  }
  scene_.setObjects(objects);
  out.timings.scene_ms = msSince(t);

  t = std::chrono::steady_clock::now();
  scanner_.scan(scene_, T_world_lidar0, T_world_lidar1,
                splitmix64(scenario_.seed * 1000003ull + static_cast<std::uint64_t>(frames_)),
                scan_);
  out.timings.raycast_ms = msSince(t);

  t = std::chrono::steady_clock::now();
  const std::vector<ObjectVisibility> vis = computeVisibility(scene_, scanner_, scan_);
  std::map<int, int> points_on;
  for (std::int32_t h : scan_.hit_id)
    if (h >= 0) ++points_on[h];
  GroundTruthFrame& gt = out.gt;
  gt = GroundTruthFrame{};
  gt.index = frames_;
  gt.stamp_s = prev_.time_s;
  gt.T_world_ego = T_world_lidar0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Box3& box = meta[i].label;
    if ((box.center_m - T_world_lidar0.translation()).norm() > sensor.max_range_m) continue;
    GroundTruthObject o;
    o.id = objects[i].id;
    o.name = meta[i].name;
    o.cls = meta[i].cls;
    o.box_world = box;
    o.speed_mps = meta[i].speed_mps;
    o.yaw_rate_radps = meta[i].yaw_rate_radps;
    auto it = points_on.find(o.id);
    o.points_on_object = it == points_on.end() ? 0 : it->second;
    o.visible_fraction = vis[i].visible_fraction;
    o.parked = meta[i].parked;
    gt.objects.push_back(std::move(o));
  }
  gt.point_hit_id = scan_.hit_id;
  out.frame.index = frames_;
  out.frame.stamp_s = prev_.time_s;
  out.frame.points = scan_.points;
  out.frame.detections.clear();
  out.timings.gt_ms = msSince(t);

  prev_ = std::move(cur);
  ++frames_;
  return true;
}

}  // namespace slammot::sim
