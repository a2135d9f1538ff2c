#include "sim/sumo/sumo_traffic.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <stdexcept>

#include <libsumo/libsumo.h>

namespace slammot::sim {
namespace {

std::atomic<bool> g_sumo_alive{false};

double asDouble(const libsumo::TraCIResults& r, int var) {
  auto it = r.find(var);
  if (it == r.end()) throw std::runtime_error("libsumo: missing subscription variable");
  auto d = std::dynamic_pointer_cast<libsumo::TraCIDouble>(it->second);
  if (!d) throw std::runtime_error("libsumo: subscription variable is not a double");
  return d->value;
}

std::string number(double v) {
  std::string s = std::to_string(v);
  return s;
}

}  // namespace

ObjectClass classFromVClass(const std::string& v) {
  static const std::map<std::string, ObjectClass> kMap = {{"passenger", ObjectClass::kCar},
                                                          {"private", ObjectClass::kCar},
                                                          {"taxi", ObjectClass::kCar},
                                                          {"evehicle", ObjectClass::kCar},
                                                          {"hov", ObjectClass::kCar},
                                                          {"emergency", ObjectClass::kCar},
                                                          {"authority", ObjectClass::kCar},
                                                          {"army", ObjectClass::kTruck},
                                                          {"delivery", ObjectClass::kVan},
                                                          {"truck", ObjectClass::kTruck},
                                                          {"trailer", ObjectClass::kTruck},
                                                          {"bus", ObjectClass::kBus},
                                                          {"coach", ObjectClass::kBus},
                                                          {"tram", ObjectClass::kBus},
                                                          {"motorcycle", ObjectClass::kMotorcycle},
                                                          {"moped", ObjectClass::kMotorcycle},
                                                          {"bicycle", ObjectClass::kCyclist},
                                                          {"pedestrian", ObjectClass::kPedestrian}};
  auto it = kMap.find(v);
  return it == kMap.end() ? ObjectClass::kUnknown : it->second;
}

std::vector<std::string> sumoCommandLine(const Scenario& s) {
  std::vector<std::string> cmd = {"sumo", "--net-file", s.sumo.net_file.string(), "--route-files",
                                  s.sumo.routes_file.string()};
  if (!s.sumo.additional_files.empty()) {
    std::string joined;
    for (const auto& f : s.sumo.additional_files)
      joined += (joined.empty() ? "" : ",") + f.string();
    cmd.insert(cmd.end(), {"--additional-files", joined});
  }
  cmd.insert(cmd.end(),
             {"--step-length", "0.1", "--time-to-teleport", "-1", "--seed",
              std::to_string(s.seed % 2147483647ull), "--no-step-log", "true", "--no-warnings",
              "true", "--duration-log.disable", "true", "--collision.action", "warn"});
  if (s.sumo.lateral_resolution_m > 0.0)
    cmd.insert(cmd.end(), {"--lateral-resolution", number(s.sumo.lateral_resolution_m)});
  else
    cmd.insert(cmd.end(), {"--lanechange.duration", number(s.sumo.lanechange_duration_s)});
  return cmd;
}

SumoTraffic::SumoTraffic(const Scenario& scenario) : scenario_(scenario) {
  if (g_sumo_alive.exchange(true))
    throw std::logic_error("SumoTraffic: libsumo allows one simulation per process");
  radius_m_ = scenario.sensor.max_range_m + scenario.sumo.context_margin_m;
  try {
    libsumo::Simulation::start(sumoCommandLine(scenario));
  } catch (const std::exception& e) {
    g_sumo_alive = false;
    throw ScenarioError(scenario.file.string() + ": sumo: SUMO failed to start: " + e.what());
  }
}

SumoTraffic::~SumoTraffic() {
  try {
    libsumo::Simulation::close();
  } catch (...) {  // closing must not throw from a destructor; SUMO is gone either way
  }
  g_sumo_alive = false;
}

void SumoTraffic::waitForEgo(double max_wait_s) {
  const double t0 = time_s();
  for (;;) {
    const auto ids = libsumo::Vehicle::getIDList();
    if (std::find(ids.begin(), ids.end(), scenario_.ego_id) != ids.end()) break;
    if (time_s() - t0 > max_wait_s || libsumo::Simulation::getMinExpectedNumber() == 0)
      throw ScenarioError(scenario_.file.string() + ": ego: vehicle '" + scenario_.ego_id +
                          "' never departs (waited " + number(time_s() - t0) + " s)");
    step();
  }
  libsumo::Vehicle::subscribeContext(
      scenario_.ego_id, libsumo::CMD_GET_VEHICLE_VARIABLE, radius_m_,
      {libsumo::VAR_POSITION3D, libsumo::VAR_ANGLE, libsumo::VAR_SLOPE, libsumo::VAR_SPEED,
       libsumo::VAR_LENGTH, libsumo::VAR_WIDTH, libsumo::VAR_HEIGHT, libsumo::VAR_TYPE});
  subscribed_ = true;
}

void SumoTraffic::step() {
  libsumo::Simulation::step();
  for (const auto& id : libsumo::Simulation::getParkingStartingVehiclesIDList())
    parked_ids_.push_back(id);
  for (const auto& id : libsumo::Simulation::getParkingEndingVehiclesIDList())
    parked_ids_.erase(std::remove(parked_ids_.begin(), parked_ids_.end(), id), parked_ids_.end());
  for (const auto& id : libsumo::Simulation::getArrivedIDList())
    parked_ids_.erase(std::remove(parked_ids_.begin(), parked_ids_.end(), id), parked_ids_.end());
}

double SumoTraffic::time_s() const { return libsumo::Simulation::getTime(); }

ObjectClass SumoTraffic::classOfType(const std::string& type_id) {
  for (const auto& [t, c] : type_classes_)
    if (t == type_id) return c;
  const ObjectClass c = classFromVClass(libsumo::VehicleType::getVehicleClass(type_id));
  type_classes_.emplace_back(type_id, c);
  return c;
}

SumoTraffic::TypeSize SumoTraffic::sizeOfType(const std::string& type_id) {
  for (const auto& [t, size] : type_sizes_)
    if (t == type_id) return size;
  const TypeSize size{libsumo::VehicleType::getLength(type_id),
                      libsumo::VehicleType::getWidth(type_id),
                      libsumo::VehicleType::getHeight(type_id)};
  type_sizes_.emplace_back(type_id, size);
  return size;
}

void SumoTraffic::appendPersons(const Eigen::Vector3d& ego_front_m,
                                std::vector<VehicleState>& out) {
  for (const auto& id : libsumo::Person::getIDList()) {
    if (!libsumo::Person::getVehicle(id).empty()) continue;  // riding: inside its vehicle's box
    const auto p = libsumo::Person::getPosition3D(id);
    if ((Eigen::Vector3d(p.x, p.y, p.z) - ego_front_m).norm() > radius_m_) continue;
    const std::string type = libsumo::Person::getTypeID(id);
    const TypeSize size = sizeOfType(type);
    VehicleState v;
    v.sumo_id = id;
    // Taken as the body's front, like a vehicle's reference point, so one conversion serves
    // both; for a body under 0.5 m deep the choice moves the box by 0.25 m at most.
    v.pose.front_bumper_m = {p.x, p.y, p.z};
    v.pose.angle_deg = libsumo::Person::getAngle(id);
    v.pose.slope_deg = libsumo::Person::getSlope(id);
    v.pose.length_m = size.length_m;
    v.pose.width_m = size.width_m;
    v.pose.height_m = size.height_m;
    v.speed_mps = libsumo::Person::getSpeed(id);
    v.cls = classOfType(type);
    out.push_back(std::move(v));
  }
}

TrafficSnapshot SumoTraffic::snapshot() {
  TrafficSnapshot snap;
  snap.time_s = time_s();
  if (!subscribed_) return snap;
  const auto results = libsumo::Vehicle::getContextSubscriptionResults(scenario_.ego_id);
  auto fill = [&](const std::string& id, const libsumo::TraCIResults& r) {
    VehicleState v;
    v.sumo_id = id;
    auto pos = std::dynamic_pointer_cast<libsumo::TraCIPosition>(r.at(libsumo::VAR_POSITION3D));
    auto type = std::dynamic_pointer_cast<libsumo::TraCIString>(r.at(libsumo::VAR_TYPE));
    if (!pos || !type) throw std::runtime_error("libsumo: unexpected subscription types");
    v.pose.front_bumper_m = {pos->x, pos->y, pos->z};
    v.pose.angle_deg = asDouble(r, libsumo::VAR_ANGLE);
    v.pose.slope_deg = asDouble(r, libsumo::VAR_SLOPE);
    v.pose.length_m = asDouble(r, libsumo::VAR_LENGTH);
    v.pose.width_m = asDouble(r, libsumo::VAR_WIDTH);
    v.pose.height_m = asDouble(r, libsumo::VAR_HEIGHT);
    v.speed_mps = asDouble(r, libsumo::VAR_SPEED);
    v.cls = classOfType(type->value);
    return v;
  };
  for (const auto& [id, r] : results) {
    if (id == scenario_.ego_id)
      snap.ego = fill(id, r);
    else
      snap.others.push_back(fill(id, r));
  }
  if (!snap.ego) return snap;  // arrived: the subscription is gone with it
  // Parked vehicles leave their lane, so the lane-based context search may miss them.
  for (const auto& id : parked_ids_) {
    if (results.count(id)) continue;
    const auto p = libsumo::Vehicle::getPosition3D(id);
    if ((Eigen::Vector3d(p.x, p.y, p.z) - snap.ego->pose.front_bumper_m).norm() > radius_m_)
      continue;
    VehicleState v;
    v.sumo_id = id;
    v.pose.front_bumper_m = {p.x, p.y, p.z};
    v.pose.angle_deg = libsumo::Vehicle::getAngle(id);
    v.pose.slope_deg = libsumo::Vehicle::getSlope(id);
    v.pose.length_m = libsumo::Vehicle::getLength(id);
    v.pose.width_m = libsumo::Vehicle::getWidth(id);
    v.pose.height_m = libsumo::Vehicle::getHeight(id);
    v.speed_mps = 0.0;
    v.cls = classOfType(libsumo::Vehicle::getTypeID(id));
    v.parked = true;
    snap.others.push_back(std::move(v));
  }
  appendPersons(snap.ego->pose.front_bumper_m, snap.others);
  for (auto& v : snap.others)
    if (!v.parked && v.speed_mps == 0.0 &&
        std::find(parked_ids_.begin(), parked_ids_.end(), v.sumo_id) != parked_ids_.end())
      v.parked = true;
  std::sort(snap.others.begin(), snap.others.end(),
            [](const VehicleState& a, const VehicleState& b) { return a.sumo_id < b.sumo_id; });
  return snap;
}

}  // namespace slammot::sim
