#pragma once
// YAML -> LidarConfig (private to sim: yaml-cpp stays out of public headers).

#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/lidar/lidar_config.hpp"

namespace slammot::sim {

/// `node` is a preset name (scalar) or a map of LidarConfig keys, optionally starting from
/// `preset: NAME`. `context` names the file and key for errors ("a.yaml: sensor").
LidarConfig parseLidarNode(const YAML::Node& node, const std::string& context);

}  // namespace slammot::sim
