#pragma once
// Key checks yaml-cpp does not make (private to sim/src/scenario): a duplicate key in a mapping
// silently keeps the first value, so a scenario edited by appending `seed: 7` would run seed 1.

#include <string>

#include <yaml-cpp/yaml.h>

namespace slammot::sim::yaml_keys {

/// "<file>:<line>:<column>" of a node (1-based, as editors count), or "<file>" without a mark.
std::string where(const std::string& file, const YAML::Node& node);

/// Throws ScenarioError "<file>:<line>:<col>: <path>: duplicate key '<k>' (first on line <n>)"
/// for the first mapping, at any depth, that holds the same scalar key twice.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& file,
                         const std::string& path = "");

}  // namespace slammot::sim::yaml_keys
