#pragma once
// YAML edge of the persistent false positives (internal to sim/src/detector).

#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/detector/detector_config.hpp"

namespace slammot::sim::detail {

/// Applies a `persistent_false_positives:` map ({enabled, anchor_radius_m, anchor_min_points,
/// car|pedestrian|cyclist: {<PersistentFpClass field>: value}}) on top of cfg.profile's values and
/// validates the result. Errors name the dotted key, e.g.
/// "persistent_false_positives.car.long_mean_lifetime_frames".
void applyPersistentFpYaml(const YAML::Node& node, DetectorConfig& cfg, const std::string& where);

/// Throws std::runtime_error naming `where` and the dotted key of the first invalid value.
void validatePersistentFp(const PersistentFpParams& params, const std::string& where);

}  // namespace slammot::sim::detail
