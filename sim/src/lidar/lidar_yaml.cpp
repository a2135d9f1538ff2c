#include "lidar_yaml.hpp"

#include <cstdlib>
#include <set>
#include <stdexcept>

#include "sim/scenario/scenario.hpp"

namespace slammot::sim {
namespace {

template <typename T>
T read(const YAML::Node& node, const std::string& key, const std::string& context) {
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(context + "." + key + ": bad value (" + e.msg + ")");
  }
}

}  // namespace

LidarConfig parseLidarNode(const YAML::Node& node, const std::string& context) {
  if (node.IsScalar()) {
    LidarConfig config = loadLidarPreset(node.as<std::string>());
    validateLidarConfig(config, context);
    return config;
  }
  if (!node.IsMap()) throw std::invalid_argument(context + ": expected a preset name or a map");
  LidarConfig c =
      node["preset"] ? loadLidarPreset(read<std::string>(node, "preset", context)) : hdl64eConfig();
  static const std::set<std::string> kKeys = {"preset",
                                              "name",
                                              "elevation_deg",
                                              "azimuth_steps",
                                              "rotation_rate_hz",
                                              "min_range_m",
                                              "max_range_m",
                                              "range_noise_sigma_m",
                                              "dropout_probability",
                                              "weak_dropout_probability",
                                              "weak_intensity_limit",
                                              "atmosphere_attenuation_per_m",
                                              "mount_height_m",
                                              "mount_forward_m",
                                              "motion_compensated",
                                              "source"};
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (!kKeys.count(key)) throw std::invalid_argument(context + "." + key + ": unknown key");
  }
  auto num = [&](const char* key, double& field) {
    if (node[key]) field = read<double>(node, key, context);
  };
  if (node["name"]) c.name = read<std::string>(node, "name", context);
  if (node["elevation_deg"])
    c.elevation_deg = read<std::vector<double>>(node, "elevation_deg", context);
  if (node["azimuth_steps"]) c.azimuth_steps = read<int>(node, "azimuth_steps", context);
  num("rotation_rate_hz", c.rotation_rate_hz);
  num("min_range_m", c.min_range_m);
  num("max_range_m", c.max_range_m);
  num("range_noise_sigma_m", c.range_noise_sigma_m);
  num("dropout_probability", c.dropout_probability);
  num("weak_dropout_probability", c.weak_dropout_probability);
  num("weak_intensity_limit", c.weak_intensity_limit);
  num("atmosphere_attenuation_per_m", c.atmosphere_attenuation_per_m);
  num("mount_height_m", c.mount_height_m);
  num("mount_forward_m", c.mount_forward_m);
  if (node["motion_compensated"])
    c.motion_compensated = read<bool>(node, "motion_compensated", context);
  validateLidarConfig(c, context);
  return c;
}

std::filesystem::path sensorPresetDir() { return scenariosDir() / "sensors"; }

LidarConfig loadLidarFile(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw std::invalid_argument(file.string() + ": sensor file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
  return parseLidarNode(root, file.string() + ": sensor");
}

LidarConfig loadLidarPreset(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::invalid_argument("sensor preset '" + name + "': not a preset name");
  const auto file = sensorPresetDir() / (name + ".yaml");
  if (!std::filesystem::exists(file))
    throw std::invalid_argument("sensor preset '" + name + "': " + file.string() + " not found");
  return loadLidarFile(file);
}

}  // namespace slammot::sim
