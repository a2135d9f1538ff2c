#pragma once
// The simulated frame stream (docs/simulation.md): SUMO traffic + Embree LiDAR + exact ground
// truth. Frame k covers the sweep [t_k, t_k + 0.1 s]: SUMO states at both ends drive the ego's
// sweep motion and the objects' motion blur; ground truth is at sweep start. Detections stay empty:
// the detector emulator is applied on top by the driver.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "sim/lidar/lidar_scanner.hpp"
#include "sim/lidar/scene.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sumo/sumo_traffic.hpp"
#include "slammot/core/frame.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {

struct SimTimings {
  double sumo_ms = 0, scene_ms = 0, raycast_ms = 0, gt_ms = 0;
  double total_ms() const { return sumo_ms + scene_ms + raycast_ms + gt_ms; }
};

struct SimFrame {
  slammot::Frame frame;  ///< Points filled, detections empty.
  slammot::GroundTruthFrame gt;
  SimTimings timings;
};

/// LiDAR pose T_world_lidar of a vehicle state: box centre (+ mount_forward along the heading),
/// mount height above the road under it, yaw from the heading, pitch from the slope.
Eigen::Isometry3d lidarPoseOf(const VehicleState& ego, const LidarConfig& sensor);

class SimulatedRun {  // one per process (libsumo is global); sequential reuse allowed
 public:
  /// Starts SUMO, waits for the ego to depart (ScenarioError after 300 s), builds the scene.
  explicit SimulatedRun(const Scenario& scenario);
  ~SimulatedRun();  ///< Closes SUMO.
  SimulatedRun(const SimulatedRun&) = delete;
  SimulatedRun& operator=(const SimulatedRun&) = delete;

  /// Produces the next frame; false when the run is over (duration reached or the ego arrived).
  bool next(SimFrame& out);
  /// Expected frames: round(duration_s / 0.1).
  int frameCount() const;
  const Scenario& scenario() const { return scenario_; }
  const LidarScanner& scanner() const { return scanner_; }

 private:
  int objectId(const std::string& name);

  Scenario scenario_;
  std::unique_ptr<SumoTraffic> traffic_;
  Scene scene_;
  LidarScanner scanner_;
  TrafficSnapshot prev_;
  ScanResult scan_;
  std::map<std::string, int> ids_;  ///< SUMO id -> stable object id, first-seen order.
  int frames_ = 0;
  bool done_ = false;
};

}  // namespace slammot::sim
