#pragma once
// SUMO in-process through libsumo (one simulation per process: libsumo is global state). Starts
// with the options docs/frames-and-conventions.md ("SUMO") requires, follows the ego with a context
// subscription, and reports every vehicle near it as SUMO sees it (front bumper, navigation angle).

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "slammot/core/conversions.hpp"
#include "slammot/core/object_class.hpp"

namespace slammot::sim {

struct VehicleState {
  std::string sumo_id;
  SumoVehiclePose pose;  ///< As libsumo reports it (front bumper, navigation angle).
  double speed_mps = 0.0;
  ObjectClass cls = ObjectClass::kCar;
  bool parked = false;  ///< Stopped in a parking place (off the lane).
};

struct TrafficSnapshot {
  double time_s = 0.0;
  std::optional<VehicleState> ego;   ///< Empty once the ego has arrived.
  std::vector<VehicleState> others;  ///< Within the subscription radius, ego excluded, by id;
                                     ///< walking persons (SUMO persons) among them.
};

/// Vehicle class of a SUMO vClass ("passenger" -> car, "delivery" -> van, "truck"/"trailer" ->
/// truck, "bus"/"coach" -> bus, "motorcycle"/"moped" -> motorcycle, "bicycle" -> cyclist (a SUMO
/// bicycle carries its rider, KITTI's Cyclist), "pedestrian").
ObjectClass classFromVClass(const std::string& vclass);

/// The sumo command line for a scenario (binary name first), as passed to Simulation::start.
std::vector<std::string> sumoCommandLine(const Scenario& scenario);

class SumoTraffic {
 public:
  /// Starts SUMO; throws std::logic_error if another SumoTraffic is alive in this process.
  explicit SumoTraffic(const Scenario& scenario);
  ~SumoTraffic();
  SumoTraffic(const SumoTraffic&) = delete;
  SumoTraffic& operator=(const SumoTraffic&) = delete;

  /// Steps until the ego is on the network and subscribes around it. Throws ScenarioError naming
  /// the scenario file and key `ego` when it has not departed within `max_wait_s`.
  void waitForEgo(double max_wait_s);
  /// One 0.1 s step.
  void step();
  double time_s() const;
  /// Current state of the ego and its surroundings (after the last step).
  TrafficSnapshot snapshot();

 private:
  struct TypeSize {
    double length_m, width_m, height_m;
  };
  ObjectClass classOfType(const std::string& type_id);
  TypeSize sizeOfType(const std::string& type_id);
  /// Walking persons within the radius (persons are not in the vehicle context subscription).
  void appendPersons(const Eigen::Vector3d& ego_front_m, std::vector<VehicleState>& out);

  Scenario scenario_;
  double radius_m_ = 130.0;
  bool subscribed_ = false;
  std::vector<std::string> parked_ids_;
  std::vector<std::pair<std::string, ObjectClass>> type_classes_;
  std::vector<std::pair<std::string, TypeSize>> type_sizes_;
};

}  // namespace slammot::sim
