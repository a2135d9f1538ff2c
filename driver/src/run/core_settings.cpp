#include "driver/run/core_settings.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core_setting_fields.hpp"
#include "driver/run/edit_distance.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "yaml_mapping.hpp"

namespace slammot::driver {
namespace {

using namespace core_fields;

std::string nodeText(const YAML::Node& node) {
  if (node.IsScalar()) return node.as<std::string>();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

[[noreturn]] void badValue(const std::string& where, const std::string& key, const YAML::Node& v,
                           const char* expected) {
  throw std::invalid_argument(where + ": key '" + key + "': expected " + expected + ", got '" +
                              nodeText(v) + "'");
}

template <typename T>
T scalarAs(const YAML::Node& v, const std::string& where, const std::string& key,
           const char* expected) {
  if (!v.IsScalar()) badValue(where, key, v, expected);
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    badValue(where, key, v, expected);
  }
}

template <typename S>
void setField(const Field<S>& f, const YAML::Node& v, const std::string& where,
              const std::string& key, S& target) {
  if (const auto* d = std::get_if<double S::*>(&f.member)) {
    const double x = scalarAs<double>(v, where, key, "a number");
    if (!std::isfinite(x)) badValue(where, key, v, "a finite number");
    target.*(*d) = x;
  } else if (const auto* i = std::get_if<int S::*>(&f.member)) {
    target.*(*i) = scalarAs<int>(v, where, key, "an integer");
  } else {
    target.*std::get<bool S::*>(f.member) = scalarAs<bool>(v, where, key, "true or false");
  }
}

template <typename S>
bool trySet(const Table<S>& table, const std::string& name, const YAML::Node& v,
            const std::string& where, const std::string& key, S& target) {
  for (const Field<S>& f : table) {
    if (name != f.name) continue;
    setField(f, v, where, key, target);
    return true;
  }
  return false;
}

/// The names a block accepts, dotted below it (`detection_noise.sigma_z_m`), for "did you mean".
template <typename S>
void addNames(const Table<S>& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const Field<S>& f : table) out.push_back(prefix + f.name);
}

[[noreturn]] void unknownKey(const std::string& where, const std::string& block,
                             const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  throw std::invalid_argument(
      where + ": unknown key '" + block + "." + key + "'" +
      (best.empty() ? "" : " (did you mean '" + block + "." + best + "'?)"));
}

/// A block's mapping: none when absent or null; anything but a mapping is an error.
YAML::Node blockMapping(const YamlBlock& b, const std::string& where, const std::string& block) {
  if (!b.node || b.node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!b.node.IsMap())
    throw std::invalid_argument(where + ": key '" + block + "' is not a mapping");
  return b.node;
}

/// One key of a class model: a field, or `detection_noise.x` / `process_noise.x`.
bool setModelKey(const std::string& rel, const YAML::Node& v, const std::string& where,
                 const std::string& full, ClassModel& m) {
  const auto dot = rel.find('.');
  if (dot == std::string::npos) return trySet(classModelFields(), rel, v, where, full, m);
  const std::string head = rel.substr(0, dot), name = rel.substr(dot + 1);
  if (head == "detection_noise")
    return trySet(detectionNoiseFields(), name, v, where, full, m.detection_noise);
  if (head == "process_noise")
    return trySet(processNoiseFields(), name, v, where, full, m.process_noise);
  return false;
}

/// A field of one of TrackerConfig's groups (flat YAML names: `beta`, not `confidence.beta`).
bool setTrackerField(const std::string& name, const YAML::Node& v, const std::string& where,
                     const std::string& full, TrackerConfig& c) {
  return trySet(confidenceFields(), name, v, where, full, c.confidence) ||
         trySet(gateFields(), name, v, where, full, c.gate) ||
         trySet(lifecycleFields(), name, v, where, full, c.lifecycle) ||
         trySet(unknownEgoFields(), name, v, where, full, c.unknown_ego) ||
         trySet(windowFields(), name, v, where, full, c.window);
}

const std::vector<std::string>& knownTrackerKeys() {
  static const std::vector<std::string> known = [] {
    std::vector<std::string> k;
    addNames(confidenceFields(), "", k);
    addNames(gateFields(), "", k);
    addNames(lifecycleFields(), "", k);
    addNames(unknownEgoFields(), "", k);
    addNames(windowFields(), "", k);
    addNames(ab3dmotFields(), "ab3dmot.", k);
    for (const std::string p : {"", "classes.car.", "classes.pedestrian.", "classes.cyclist."}) {
      addNames(classModelFields(), p, k);
      addNames(detectionNoiseFields(), p + "detection_noise.", k);
      addNames(processNoiseFields(), p + "process_noise.", k);
    }
    return k;
  }();
  return known;
}

/// Keys whose value is a block: `detection_noise: {sigma_z_m: 0.3}` or `detection_noise.sigma_z_m`.
bool isBlockKey(const std::string& key) {
  static const std::set<std::string> blocks = [] {
    std::set<std::string> b{"ab3dmot", "classes", "detection_noise", "process_noise"};
    for (const std::string c : {"car", "pedestrian", "cyclist"}) {
      b.insert("classes." + c);
      b.insert("classes." + c + ".detection_noise");
      b.insert("classes." + c + ".process_noise");
    }
    return b;
  }();
  return blocks.count(key) > 0;
}

/// Applies one tracker key (a field, or a dotted field of a nested block). A class-model key at
/// the top level (`confirm_hits`) sets every class; `classes.pedestrian.confirm_hits` one class.
void applyTrackerKey(const std::string& key, const YAML::Node& v, const std::string& where,
                     TrackerConfig& c, std::set<std::string>& seen) {
  const std::string full = "tracker." + key;
  if (key == "method")
    throw std::invalid_argument(where + ": key 'tracker.method' is not settable (use --method)");
  if (isBlockKey(key)) {
    if (!v.IsMap()) badValue(where, full, v, "a mapping");
    for (const auto& kv : v)
      applyTrackerKey(key + "." + kv.first.as<std::string>(), kv.second, where, c, seen);
    return;
  }
  bool known = false;
  if (key.rfind("classes.", 0) == 0) {
    const auto dot = key.find('.', 8);
    const std::string cls = key.substr(8, dot == std::string::npos ? dot : dot - 8);
    ClassModel* m = cls == "car"          ? &c.classes.car
                    : cls == "pedestrian" ? &c.classes.pedestrian
                    : cls == "cyclist"    ? &c.classes.cyclist
                                          : nullptr;
    known = m != nullptr && dot != std::string::npos &&
            setModelKey(key.substr(dot + 1), v, where, full, *m);
  } else if (setModelKey(key, v, where, full, c.classes.car)) {
    known = setModelKey(key, v, where, full, c.classes.pedestrian) &&
            setModelKey(key, v, where, full, c.classes.cyclist);
  } else if (key.rfind("ab3dmot.", 0) == 0) {
    known = trySet(ab3dmotFields(), key.substr(8), v, where, full, c.ab3dmot);
  } else {
    known = setTrackerField(key, v, where, full, c);
  }
  if (!known) unknownKey(where, "tracker", key, knownTrackerKeys());
  seen.insert(key);
}

template <typename S>
void applyFlat(const YAML::Node& block, const Table<S>& table, const std::string& name,
               const std::string& where, S& target, const char* not_settable, const char* instead) {
  std::vector<std::string> known;
  addNames(table, "", known);
  for (const auto& kv : block) {
    const std::string key = kv.first.as<std::string>();
    if (not_settable && key == not_settable)
      throw std::invalid_argument(where + ": key '" + name + "." + key + "' is not settable (use " +
                                  instead + ")");
    if (!trySet(table, key, kv.second, where, name + "." + key, target))
      unknownKey(where, name, key, known);
  }
}

/// The core's validators name fields as "OdometryConfig.x"; say "odometry.x" like the YAML.
[[noreturn]] void rethrowValidation(const std::string& where, std::string msg) {
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"OdometryConfig.", "odometry."},
        {"JointConfig.", "joint."}})
    if (msg.rfind(from, 0) == 0) msg = to + msg.substr(from.size());
  throw std::invalid_argument(where + ": " + msg);
}

}  // namespace

bool isCoreBlock(const std::string& block) {
  return block == "tracker" || block == "odometry" || block == "joint";
}

YamlBlock& coreBlock(CoreBlocks& blocks, const std::string& block) {
  if (block == "tracker") return blocks.tracker;
  if (block == "odometry") return blocks.odometry;
  if (block == "joint") return blocks.joint;
  throw std::invalid_argument("'" + block + "' is not a core block (tracker, odometry, joint)");
}

void applyCoreSettings(const CoreBlocks& blocks, const std::string& where, SlamMotConfig& config) {
  std::set<std::string> seen;
  for (const auto& kv : blockMapping(blocks.tracker, where, "tracker"))
    applyTrackerKey(kv.first.as<std::string>(), kv.second, where, config.tracker, seen);
  applyFlat(blockMapping(blocks.odometry, where, "odometry"), odometryFields(), "odometry", where,
            config.odometry, "remove_dynamic", "--keep-dynamic-points");
  applyFlat(blockMapping(blocks.joint, where, "joint"), jointFields(), "joint", where, config.joint,
            nullptr, nullptr);
  // AB3DMOT reports up to max_age - 1 predicted frames (trackerConfigFor); keep that rule.
  const bool ab3dmot =
      config.method == PipelineMethod::kAb3dmot || config.tracker.method == TrackerMethod::kAb3dmot;
  if (ab3dmot && seen.count("ab3dmot.max_age_frames") && !seen.count("max_reported_misses")) {
    for (const std::string cls : {"car", "pedestrian", "cyclist"}) {
      if (seen.count("classes." + cls + ".max_reported_misses")) continue;
      config.tracker.model(*parseObjectClass(cls)).max_reported_misses =
          config.tracker.ab3dmot.max_age_frames - 1;
    }
  }
  try {
    validateTrackerConfig(config.tracker);
    validateOdometryConfig(config.odometry);
    validateJointConfig(config.joint);
  } catch (const std::invalid_argument& e) {
    rethrowValidation(where, e.what());
  }
}

SlamMotConfig coreConfigFor(PipelineMethod method, const CoreBlocks& blocks,
                            const std::string& where) {
  SlamMotConfig config = slamMotConfigFor(method);
  applyCoreSettings(blocks, where, config);
  return config;
}

std::vector<MethodSetup> resolveMethods(const std::vector<PipelineMethod>& methods,
                                        const CoreBlocks& blocks, const std::string& where,
                                        bool remove_dynamic_points) {
  std::vector<MethodSetup> out;
  for (const PipelineMethod m : methods) {
    out.push_back({m, coreConfigFor(m, blocks, where)});
    out.back().config.remove_dynamic_points = remove_dynamic_points;
  }
  return out;
}

}  // namespace slammot::driver
