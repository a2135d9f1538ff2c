#pragma once
// The scenario's world blocks: `buildings:` and `scene:` (obstacles, parked vehicles, street
// furniture), read into the Scenario (private to sim/src/scenario).

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "scenario_yaml.hpp"
#include "sim/scenario/scenario.hpp"
#include "sumo_xml.hpp"

namespace slammot::sim::scenario_yaml {

void readBuildings(const YAML::Node& node, const Ctx& ctx, const fs::path& dir, const NetInfo& net,
                   Scenario& s);
void readScene(const YAML::Node& node, const Ctx& ctx, const fs::path& dir, const NetInfo& net,
               Scenario& s);

}  // namespace slammot::sim::scenario_yaml
