#pragma once
// Object classes shared by the simulator, the detector, the tracker and KITTI I/O.

#include <optional>
#include <string>
#include <string_view>

namespace slammot {

enum class ObjectClass {
  kCar,
  kVan,
  kTruck,
  kBus,
  kMotorcycle,
  kBicycle,
  kPedestrian,
  kCyclist,
  kUnknown,
};

/// Lowercase name ("car", "van", ...), stable for files and JSON.
std::string_view toString(ObjectClass cls);
/// Parses the lowercase names above and KITTI's capitalised ones ("Car", "Van", "Truck",
/// "Pedestrian", "Cyclist", "Person_sitting" -> pedestrian, "Tram" -> bus, "Misc" -> unknown).
std::optional<ObjectClass> parseObjectClass(std::string_view name);
/// KITTI evaluation class the object counts as: car-like classes map to kCar (van/truck/bus are
/// neighbours handled by the evaluator), motorcycle/bicycle riders to kCyclist.
ObjectClass kittiEvalClass(ObjectClass cls);

}  // namespace slammot
