#include "slammot/core/object_class.hpp"

#include <array>
#include <utility>

namespace slammot {

std::string_view toString(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kCar: return "car";
    case ObjectClass::kVan: return "van";
    case ObjectClass::kTruck: return "truck";
    case ObjectClass::kBus: return "bus";
    case ObjectClass::kMotorcycle: return "motorcycle";
    case ObjectClass::kBicycle: return "bicycle";
    case ObjectClass::kPedestrian: return "pedestrian";
    case ObjectClass::kCyclist: return "cyclist";
    case ObjectClass::kUnknown: return "unknown";
  }
  return "unknown";
}

std::optional<ObjectClass> parseObjectClass(std::string_view name) {
  static const std::array<std::pair<std::string_view, ObjectClass>, 20> kNames = {{
      {"car", ObjectClass::kCar},
      {"Car", ObjectClass::kCar},
      {"van", ObjectClass::kVan},
      {"Van", ObjectClass::kVan},
      {"truck", ObjectClass::kTruck},
      {"Truck", ObjectClass::kTruck},
      {"bus", ObjectClass::kBus},
      {"Tram", ObjectClass::kBus},
      {"motorcycle", ObjectClass::kMotorcycle},
      {"bicycle", ObjectClass::kBicycle},
      {"pedestrian", ObjectClass::kPedestrian},
      {"Pedestrian", ObjectClass::kPedestrian},
      {"Person_sitting", ObjectClass::kPedestrian},
      {"Person", ObjectClass::kPedestrian},
      {"cyclist", ObjectClass::kCyclist},
      {"Cyclist", ObjectClass::kCyclist},
      {"unknown", ObjectClass::kUnknown},
      {"Misc", ObjectClass::kUnknown},
      {"DontCare", ObjectClass::kUnknown},
      {"Bus", ObjectClass::kBus},
  }};
  for (const auto& [n, c] : kNames) {
    if (n == name) return c;
  }
  return std::nullopt;
}

ObjectClass kittiEvalClass(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kCar:
    case ObjectClass::kVan:
    case ObjectClass::kTruck:
    case ObjectClass::kBus: return ObjectClass::kCar;
    case ObjectClass::kMotorcycle:
    case ObjectClass::kBicycle:
    case ObjectClass::kCyclist: return ObjectClass::kCyclist;
    case ObjectClass::kPedestrian: return ObjectClass::kPedestrian;
    case ObjectClass::kUnknown: return ObjectClass::kUnknown;
  }
  return ObjectClass::kUnknown;
}

}  // namespace slammot
