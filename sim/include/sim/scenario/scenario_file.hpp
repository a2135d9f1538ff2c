#pragma once
// A scenario together with its file's YAML: sim reads its own parts (scenario.hpp); the blocks it
// does not use (detector, evaluation, expected, methods, tracker, odometry, joint) are handed to
// the driver as nodes, so they keep their line numbers and nobody re-reads the file for them.

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/scenario.hpp"

namespace slammot::sim {

struct ScenarioFile {
  Scenario scenario;
  YAML::Node yaml;  ///< The whole file, checked: known top-level keys, no duplicate key.
};

/// As loadScenario, keeping the parsed file.
ScenarioFile loadScenarioFile(const std::filesystem::path& name_or_path);

}  // namespace slammot::sim
