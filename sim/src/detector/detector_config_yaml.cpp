// YAML edge of the detector emulator: text or a node in, DetectorConfig / DetectorProfile out.

#include <cmath>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "persistent_fp_yaml.hpp"
#include "sim/detector/detector_config.hpp"

namespace slammot::sim {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& what) {
  throw std::runtime_error(where + ": detector key '" + key + "': " + what);
}

template <typename T>
T scalarAs(const YAML::Node& node, const std::string& where, const std::string& key) {
  if (!node.IsScalar()) fail(where, key, "expected a scalar");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(where, key, std::string("bad value '") + node.Scalar() + "'");
  }
}

double finiteDouble(const YAML::Node& node, const std::string& where, const std::string& key) {
  const double v = scalarAs<double>(node, where, key);
  if (!std::isfinite(v)) fail(where, key, "not a finite number");
  return v;
}

YAML::Node parseMap(const std::string& text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(where + ": malformed YAML: " + e.what());
  }
  if (!root.IsNull() && !root.IsMap()) throw std::runtime_error(where + ": expected a map");
  return root;
}

/// Sets a numeric profile field; false when `key` names none.
bool setProfileField(DetectorProfile& p, const std::string& key, const YAML::Node& value,
                     const std::string& where) {
  for (const auto& f : detectorProfileFields()) {
    if (key == f.key) {
      p.*(f.member) = finiteDouble(value, where, key);
      return true;
    }
  }
  if (key == "raw_score_kind") {
    const auto kind = scalarAs<std::string>(value, where, key);
    if (kind == "sigmoid") {
      p.raw_score_kind = RawScoreKind::kSigmoid;
    } else if (kind == "linear") {
      p.raw_score_kind = RawScoreKind::kLinear;
    } else {
      fail(where, key, "expected sigmoid or linear, got '" + kind + "'");
    }
    return true;
  }
  return false;
}

DetectorProfile profileFromNode(const YAML::Node& node, const std::string& where) {
  DetectorProfile p;
  if (const YAML::Node base = node["base"]) {
    try {
      p = detectorProfileByName(scalarAs<std::string>(base, where, "base"));
    } catch (const std::invalid_argument& e) {
      fail(where, "base", e.what());
    }
  }
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (key == "base") continue;
    if (key == "name") {
      p.name = scalarAs<std::string>(kv.second, where, key);
    } else if (!setProfileField(p, key, kv.second, where)) {
      fail(where, key, "unknown profile key");
    }
  }
  return p;
}

DetectorProfile profileOf(const YAML::Node& prof, const std::string& where,
                          const std::string& key) {
  if (prof.IsMap()) return profileFromNode(prof, where + ": " + key);
  try {
    return detectorProfileByName(scalarAs<std::string>(prof, where, key));
  } catch (const std::invalid_argument& e) {
    fail(where, key, e.what());
  }
}

/// `forced_gaps: [{object_id, start_frame, length_frames, repeat_every_frames}, ...]`.
std::vector<ForcedGap> forcedGapsOf(const YAML::Node& v, const std::string& where) {
  const std::string key = "forced_gaps";
  std::vector<ForcedGap> gaps;
  if (!v.IsSequence()) fail(where, key, "expected a list");
  for (const auto& g : v) {
    if (!g.IsMap()) fail(where, key, "each gap must be a map");
    ForcedGap gap;
    for (const auto& gk : g) {
      const auto k = gk.first.as<std::string>();
      if (k == "object_id") {
        gap.object_id = scalarAs<int>(gk.second, where + ": forced_gaps", k);
      } else if (k == "start_frame") {
        gap.start_frame = scalarAs<int>(gk.second, where + ": forced_gaps", k);
      } else if (k == "length_frames") {
        gap.length_frames = scalarAs<int>(gk.second, where + ": forced_gaps", k);
      } else if (k == "repeat_every_frames") {
        gap.repeat_every_frames = scalarAs<int>(gk.second, where + ": forced_gaps", k);
      } else {
        fail(where + ": forced_gaps", k,
             "unknown key (object_id, start_frame, length_frames, repeat_every_frames)");
      }
    }
    if (gap.length_frames < 0) fail(where + ": forced_gaps", "length_frames", "must be >= 0");
    if (gap.repeat_every_frames < 0 ||
        (gap.repeat_every_frames > 0 && gap.repeat_every_frames <= gap.length_frames)) {
      fail(where + ": forced_gaps", "repeat_every_frames",
           "must be 0 or longer than length_frames");
    }
    gaps.push_back(gap);
  }
  return gaps;
}

}  // namespace

const DetectorProfile& DetectorConfig::profileFor(ObjectClass cls) const {
  const ObjectClass c = kittiEvalClass(cls);
  if (c == ObjectClass::kPedestrian && pedestrian_profile) return *pedestrian_profile;
  if (c == ObjectClass::kCyclist && cyclist_profile) return *cyclist_profile;
  return profile;
}

bool inForcedGap(const ForcedGap& gap, int object_id, int frame_index) {
  if (gap.object_id != -1 && gap.object_id != object_id) return false;
  int offset = frame_index - gap.start_frame;
  if (offset < 0) return false;
  if (gap.repeat_every_frames > 0) offset %= gap.repeat_every_frames;
  return offset < gap.length_frames;
}

DetectorProfile detectorProfileFromYaml(const std::string& yaml_text, const std::string& where) {
  const YAML::Node root = parseMap(yaml_text, where);
  return root.IsNull() ? DetectorProfile{} : profileFromNode(root, where);
}

DetectorConfig detectorConfigFromYaml(const std::string& yaml_text, const std::string& where) {
  return detectorConfigFromNode(parseMap(yaml_text, where), where);
}

DetectorConfig detectorConfigFromNode(const YAML::Node& root, const std::string& where) {
  DetectorConfig cfg;
  if (!root || root.IsNull()) return cfg;
  if (!root.IsMap()) throw std::runtime_error(where + ": expected a map");

  // The profile first, so that shortcuts and overrides apply on top of it whatever the key order.
  if (const YAML::Node prof = root["profile"]) cfg.profile = profileOf(prof, where, "profile");
  cfg.persistent_fp_enabled = cfg.profile.persistent_fp.enabled;
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "profile") continue;
    if (key == "pedestrian_profile") {
      cfg.pedestrian_profile = profileOf(v, where, key);
    } else if (key == "cyclist_profile") {
      cfg.cyclist_profile = profileOf(v, where, key);
    } else if (key == "seed") {
      cfg.seed = scalarAs<std::uint64_t>(v, where, key);
    } else if (key == "random_miss_rate") {
      cfg.random_miss_rate = finiteDouble(v, where, key);
      if (cfg.random_miss_rate < 0.0 || cfg.random_miss_rate >= 1.0)
        fail(where, key, "must be in [0, 1)");
    } else if (key == "random_miss_mean_run_frames") {
      cfg.random_miss_mean_run_frames = finiteDouble(v, where, key);
      if (cfg.random_miss_mean_run_frames < 1.0) fail(where, key, "must be >= 1");
    } else if (key == "ground_z_sensor_m") {
      cfg.ground_z_sensor_m = finiteDouble(v, where, key);
    } else if (key == "fp_rate_per_frame" || key == "duplicate_rate") {
      setProfileField(cfg.profile, key, v, where);
    } else if (key == "overrides") {
      if (!v.IsMap()) fail(where, key, "expected a map of profile fields");
      for (const auto& o : v) {
        const auto field = o.first.as<std::string>();
        if (field == "name" ||
            !setProfileField(cfg.profile, field, o.second, where + ": overrides")) {
          fail(where + ": overrides", field, "unknown profile key");
        }
      }
    } else if (key == "persistent_false_positives") {
      continue;  // after the loop, on top of the profile and its overrides
    } else if (key == "forced_gaps") {
      cfg.forced_gaps = forcedGapsOf(v, where);
    } else {
      fail(where, key, "unknown key");
    }
  }
  if (cfg.profile.fp_rate_per_frame < 0.0) fail(where, "fp_rate_per_frame", "must be >= 0");
  const auto checkFov = [&](const DetectorProfile& p, const std::string& key) {
    if (!(p.fp_rate_fov_deg > 0.0 && p.fp_rate_fov_deg <= 360.0))
      fail(where, key + ".fp_rate_fov_deg", "must be in (0, 360]");
    if (!(p.fp_clutter_range_exponent >= 0.0 && p.fp_clutter_range_exponent <= 4.0))
      fail(where, key + ".fp_clutter_range_exponent", "must be in [0, 4]");
  };
  checkFov(cfg.profile, "profile");
  if (cfg.pedestrian_profile) checkFov(*cfg.pedestrian_profile, "pedestrian_profile");
  if (cfg.cyclist_profile) checkFov(*cfg.cyclist_profile, "cyclist_profile");
  if (const YAML::Node pfp = root["persistent_false_positives"])
    detail::applyPersistentFpYaml(pfp, cfg, where);
  return cfg;
}

}  // namespace slammot::sim
