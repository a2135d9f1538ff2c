#include "driver/run/yaml_overrides.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "driver/run/core_settings.hpp"
#include "yaml_mapping.hpp"

namespace slammot::driver {
namespace {

/// Whether `key` names a detector profile, which a file may give by name and an override extend.
bool isProfileKey(const std::string& key) {
  return key.size() >= 7 && key.compare(key.size() - 7, 7, "profile") == 0;
}

// Merges `over` into `base` in place (yaml-cpp nodes share storage: blocks are clones of the file).
// A map merged onto a scalar would silently drop what the scalar said: a profile given by name
// becomes {base: name} first (so `detector.cyclist_profile.x=v` extends the file's profile instead
// of replacing it with the defaults); any other scalar cannot take a key.
void merge(YAML::Node base, const YAML::Node& over, const std::string& path) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const std::string dotted = path.empty() ? key : path + "." + key;
    if (kv.second.IsMap() && base[key] && base[key].IsScalar()) {
      if (!isProfileKey(key))
        throw std::invalid_argument("key '" + dotted + "' is a value ('" +
                                    base[key].as<std::string>() +
                                    "'), not a mapping: it cannot take '" + dotted + ".*'");
      YAML::Node named(YAML::NodeType::Map);
      named["base"] = base[key].as<std::string>();
      base[key] = named;
    }
    if (kv.second.IsMap() && base[key] && base[key].IsMap()) {
      merge(base[key], kv.second, dotted);
    } else {
      base[key] = YAML::Clone(kv.second);
    }
  }
}

std::string emit(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

/// An absent or null block is an empty mapping; anything else but a mapping cannot take a key.
void mergeInto(YamlBlock& block, const YAML::Node& over, const std::string& where) {
  if (!block.node || block.node.IsNull()) block.node.reset(YAML::Node(YAML::NodeType::Map));
  if (!block.node.IsMap()) throw std::invalid_argument(where + ": base block is not a mapping");
  try {
    merge(block.node, over, "");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  block.overridden = true;
}

}  // namespace

YAML::Node parseYamlMapping(const std::string& text, const std::string& where,
                            const std::string& what) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": " + what + " does not parse: " + e.what());
  }
  if (node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) throw std::invalid_argument(where + ": " + what + " is not a mapping");
  return node;
}

std::string YamlBlock::recordedText() const {
  if (!node) return "";
  return overridden ? emit(node) + "\n" : emit(node);
}

YamlBlock fileBlock(const YAML::Node& root, const std::string& key) {
  const YAML::Node node = root[key];
  YamlBlock block;
  if (node) block.node.reset(YAML::Clone(node));
  return block;
}

void mergeYamlOverride(YamlBlock& block, const std::string& override_yaml,
                       const std::string& where) {
  const YAML::Node over = parseYamlMapping(override_yaml, where, "override");
  mergeInto(block, over, where);
}

void setYamlKey(YamlBlock& block, const std::string& dotted_path, const std::string& value_yaml,
                const std::string& where) {
  std::vector<std::string> keys;
  std::stringstream ss(dotted_path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw std::invalid_argument(where + ": empty key in '" + dotted_path + "'");
    keys.push_back(k);
  }
  if (keys.empty()) throw std::invalid_argument(where + ": empty key path");
  YAML::Node value;
  try {
    value = YAML::Load(value_yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": value '" + value_yaml + "' does not parse: " + e.what());
  }
  // Build the override as nested maps, then merge, so one code path handles both flags.
  YAML::Node over(YAML::NodeType::Map);
  YAML::Node cursor = over;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    cursor[keys[i]] = YAML::Node(YAML::NodeType::Map);
    cursor.reset(cursor[keys[i]]);
  }
  cursor[keys.back()] = value;
  mergeInto(block, over, where);
}

SetOverride parseSetOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument("--set '" + text + "': expected BLOCK.KEY=VALUE");
  const std::string key = text.substr(0, eq);
  const auto dot = key.find('.');
  SetOverride o;
  o.block = key.substr(0, dot);
  o.path = dot == std::string::npos ? "" : key.substr(dot + 1);
  o.value = text.substr(eq + 1);
  if (o.block != "detector" && o.block != "evaluation" && !isCoreBlock(o.block))
    throw std::invalid_argument("--set '" + text + "': unknown block '" + o.block +
                                "' (expected detector.*, evaluation.*, tracker.*, odometry.* or "
                                "joint.*)");
  if (o.path.empty()) throw std::invalid_argument("--set '" + text + "': empty key");
  return o;
}

}  // namespace slammot::driver
