#pragma once
// Built-in per-class detector profiles (internal; reached through detectorProfileByName).

#include "sim/detector/detector_profile.hpp"

namespace slammot::sim::detail {

DetectorProfile pointrcnnPedestrianProfile();  ///< "pointrcnn-pedestrian"
DetectorProfile pointrcnnCyclistProfile();     ///< "pointrcnn-cyclist"

}  // namespace slammot::sim::detail
