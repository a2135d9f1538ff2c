#pragma once
// Per-run figures of a simulated scenario, gathered frame by frame from SimulatedRun's ground
// truth: objects in range, occlusion events (an object in range whose LiDAR returns drop to zero
// for a while and come back), the largest per-frame displacement beyond what its speed explains.

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "sim/simulation.hpp"
#include "slammot/core/angles.hpp"

namespace slammot::test {

struct ScenarioStats {
  int frames = 0;
  double first_stamp_s = -1.0;  ///< Sweep start of frame 0 (the ego's departure).
  long gt_in_range_total = 0;   ///< Sum over frames of GT objects within the sensor range.
  int gt_in_range_max = 0;
  int distinct_objects = 0;
  int hidden_events = 0;             ///< Zero-point runs of any length, ended by a return.
  int occlusion_events_5_20 = 0;     ///< ... of 5 to 20 frames, object within near_m meanwhile.
  int longest_occlusion_frames = 0;  ///< Longest such run within near_m.
  double max_excess_step_m = 0.0;    ///< max |centre step| - speed dt - L/2 |yaw step|.
  std::string max_excess_object;
  double max_ego_step_m = 0.0;
  double meanGtInRange() const { return frames ? double(gt_in_range_total) / frames : 0.0; }
};

/// Accumulates ScenarioStats; feed it every SimFrame in order, then call finish().
class ScenarioStatsCollector {
 public:
  /// near_m: an occlusion only counts while the object is this close (an unoccluded car still
  /// gets tens of HDL-64E returns at 100 m, so zero points within 80 m means something hides it).
  explicit ScenarioStatsCollector(double near_m = 80.0) : near_m_(near_m) {}

  void add(const sim::SimFrame& f) {
    if (stats_.frames == 0) stats_.first_stamp_s = f.gt.stamp_s;
    const Eigen::Vector3d ego = f.gt.T_world_ego.translation();
    if (stats_.frames > 0)
      stats_.max_ego_step_m = std::max(stats_.max_ego_step_m, (ego - last_ego_).norm());
    last_ego_ = ego;
    stats_.gt_in_range_total += static_cast<long>(f.gt.objects.size());
    stats_.gt_in_range_max =
        std::max(stats_.gt_in_range_max, static_cast<int>(f.gt.objects.size()));
    for (const GroundTruthObject& o : f.gt.objects) {
      Track& t = tracks_[o.id];
      const bool near = (o.box_world.center_m - ego).norm() <= near_m_;
      if (t.last_frame == stats_.frames - 1) {
        const double step = (o.box_world.center_m - t.centre).norm();
        // SUMO moves the front bumper at the speed; the centre, L/2 behind it, also swings with
        // the heading change.
        const double swing =
            0.5 * o.box_world.length_m * std::abs(angleDiff(o.box_world.yaw_rad, t.yaw_rad));
        const double excess = step - std::max(t.speed_mps, o.speed_mps) * kDt_s - swing;
        if (excess > stats_.max_excess_step_m) {
          stats_.max_excess_step_m = excess;
          stats_.max_excess_object = o.name;
        }
      } else {
        t.hidden = 0;  // left the range: a gap across it is no occlusion
        t.seen = false;
      }
      if (o.points_on_object > 0) {
        if (t.seen && t.hidden > 0) {
          ++stats_.hidden_events;
          if (t.hidden_near) {
            if (t.hidden >= 5 && t.hidden <= 20) ++stats_.occlusion_events_5_20;
            stats_.longest_occlusion_frames = std::max(stats_.longest_occlusion_frames, t.hidden);
          }
        }
        t.seen = true;
        t.hidden = 0;
        t.hidden_near = true;
      } else if (t.seen) {
        if (t.hidden == 0) t.hidden_near = true;
        ++t.hidden;
        t.hidden_near = t.hidden_near && near;
      }
      t.centre = o.box_world.center_m;
      t.yaw_rad = o.box_world.yaw_rad;
      t.speed_mps = o.speed_mps;
      t.last_frame = stats_.frames;
    }
    ++stats_.frames;
  }

  ScenarioStats finish() {
    stats_.distinct_objects = static_cast<int>(tracks_.size());
    return stats_;
  }

 private:
  static constexpr double kDt_s = 0.1;
  struct Track {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double yaw_rad = 0.0;
    double speed_mps = 0.0;
    int last_frame = -2;
    bool seen = false;        ///< Had returns since it (re)entered the range.
    int hidden = 0;           ///< Current run of zero-point frames.
    bool hidden_near = true;  ///< The run stayed within near_m.
  };
  double near_m_;
  ScenarioStats stats_;
  Eigen::Vector3d last_ego_ = Eigen::Vector3d::Zero();
  std::map<int, Track> tracks_;
};

}  // namespace slammot::test
