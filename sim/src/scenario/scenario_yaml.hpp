#pragma once
// Reading helpers of the scenario loader (private to sim/src/scenario): the dotted-key context of
// error messages and typed, checked lookups.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/text_file.hpp"
#include "yaml_keys.hpp"

namespace slammot::sim::scenario_yaml {

namespace fs = std::filesystem;

/// Reading context: the file and the dotted key path, for error messages.
struct Ctx {
  std::string file;
  std::string key;
  Ctx operator/(const std::string& k) const { return {file, key.empty() ? k : key + "." + k}; }
  Ctx at(std::size_t i) const { return {file, key + "[" + std::to_string(i) + "]"}; }
  [[noreturn]] void fail(const std::string& why) const {
    throw ScenarioError(file + ": " + key + ": " + why);
  }
  /// As fail, with the line and column of `node` (editors jump there).
  [[noreturn]] void failAt(const YAML::Node& node, const std::string& why) const {
    throw ScenarioError(yaml_keys::where(file, node) + ": " + key + ": " + why);
  }
};

inline void checkKeys(const YAML::Node& node, const Ctx& ctx,
                      const std::set<std::string>& allowed) {
  if (!node.IsMap()) ctx.fail("expected a map");
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) ctx.failAt(kv.first, "a key must be a plain name, not a list or map");
    const auto k = kv.first.as<std::string>();
    if (!allowed.count(k)) (ctx / k).failAt(kv.first, "unknown key");
  }
}

template <typename T>
T get(const YAML::Node& node, const std::string& key, const Ctx& ctx) {
  if (!node[key]) (ctx / key).fail("missing");
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception& e) {
    (ctx / key).failAt(node[key], "bad value (" + e.msg + ")");
  }
}

template <typename T>
T getOr(const YAML::Node& node, const std::string& key, const Ctx& ctx, T fallback) {
  return node[key] ? get<T>(node, key, ctx) : fallback;
}

inline fs::path existingFile(const fs::path& dir, const std::string& rel, const Ctx& ctx) {
  const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : dir / rel;
  if (!fs::is_regular_file(p)) ctx.fail("file not found: " + p.string());
  requireTextFile(p, ctx.file + ": " + ctx.key + " (SUMO XML)");
  return p;
}

inline Eigen::Vector2d vec2(const YAML::Node& node, const std::string& key, const Ctx& ctx) {
  const auto v = get<std::vector<double>>(node, key, ctx);
  if (v.size() != 2) (ctx / key).fail("expected [x, y]");
  return {v[0], v[1]};
}

}  // namespace slammot::sim::scenario_yaml
