#include "persistent_fp_yaml.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace slammot::sim::detail {
namespace {

const std::string kRoot = "persistent_false_positives";

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& what) {
  throw std::runtime_error(where + ": detector key '" + key + "': " + what);
}

double number(const YAML::Node& node, const std::string& where, const std::string& key) {
  if (!node.IsScalar()) fail(where, key, "expected a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(where, key, "bad value '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(where, key, "not a finite number");
  return v;
}

struct ClassField {
  const char* key;
  double PersistentFpClass::*member;
};
constexpr ClassField kClassFields[] = {
    {"birth_rate_per_frame", &PersistentFpClass::birth_rate_per_frame},
    {"min_lifetime_frames", &PersistentFpClass::min_lifetime_frames},
    {"short_mean_lifetime_frames", &PersistentFpClass::short_mean_lifetime_frames},
    {"long_lifetime_fraction", &PersistentFpClass::long_lifetime_fraction},
    {"long_mean_lifetime_frames", &PersistentFpClass::long_mean_lifetime_frames},
    {"jitter_sigma_m", &PersistentFpClass::jitter_sigma_m},
    {"score_mean_excess", &PersistentFpClass::score_mean_excess},
    {"score_sigma", &PersistentFpClass::score_sigma},
    {"interior_detect_probability", &PersistentFpClass::interior_detect_probability},
};

struct OptionalField {
  const char* key;
  std::optional<double> PersistentFpClass::*member;
};
constexpr OptionalField kOptionalFields[] = {
    {"long_score_mean_excess", &PersistentFpClass::long_score_mean_excess},
    {"long_interior_detect_probability", &PersistentFpClass::long_interior_detect_probability},
};

void applyClass(const YAML::Node& node, PersistentFpClass& c, const std::string& where,
                const std::string& prefix) {
  if (!node.IsMap()) fail(where, prefix, "expected a map of phantom fields");
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    bool known = false;
    for (const ClassField& f : kClassFields) {
      if (key != f.key) continue;
      c.*(f.member) = number(kv.second, where, prefix + "." + key);
      known = true;
    }
    for (const OptionalField& f : kOptionalFields) {
      if (key != f.key) continue;
      c.*(f.member) = number(kv.second, where, prefix + "." + key);
      known = true;
    }
    if (!known) {
      fail(where, prefix + "." + key,
           "unknown key (birth_rate_per_frame, min_lifetime_frames, short_mean_lifetime_frames, "
           "long_lifetime_fraction, long_mean_lifetime_frames, jitter_sigma_m, score_mean_excess, "
           "score_sigma, interior_detect_probability, long_score_mean_excess, "
           "long_interior_detect_probability)");
    }
  }
}

void validateClass(const PersistentFpClass& c, const std::string& where,
                   const std::string& prefix) {
  if (c.birth_rate_per_frame < 0.0) fail(where, prefix + ".birth_rate_per_frame", "must be >= 0");
  if (c.min_lifetime_frames < 1.0 || c.min_lifetime_frames != std::floor(c.min_lifetime_frames)) {
    fail(where, prefix + ".min_lifetime_frames", "must be a whole number >= 1");
  }
  for (const auto& [key, mean] :
       {std::make_pair("short_mean_lifetime_frames", c.short_mean_lifetime_frames),
        std::make_pair("long_mean_lifetime_frames", c.long_mean_lifetime_frames)}) {
    if (mean < c.min_lifetime_frames) {
      fail(where, prefix + "." + key,
           "must be >= min_lifetime_frames (" + std::to_string(c.min_lifetime_frames) + ")");
    }
  }
  if (c.long_lifetime_fraction < 0.0 || c.long_lifetime_fraction > 1.0) {
    fail(where, prefix + ".long_lifetime_fraction", "must be in [0, 1]");
  }
  if (c.jitter_sigma_m < 0.0) fail(where, prefix + ".jitter_sigma_m", "must be >= 0");
  if (c.score_mean_excess <= 0.0) fail(where, prefix + ".score_mean_excess", "must be > 0");
  if (c.score_sigma < 0.0) fail(where, prefix + ".score_sigma", "must be >= 0");
  for (const auto& [key, q] :
       {std::make_pair("interior_detect_probability", c.interior_detect_probability),
        std::make_pair("long_interior_detect_probability", c.interiorDetectProbability(true))}) {
    if (!(q > 0.0 && q <= 1.0)) fail(where, prefix + "." + key, "must be in (0, 1]");
  }
  if (c.scoreMeanExcess(true) <= 0.0)
    fail(where, prefix + ".long_score_mean_excess", "must be > 0");
}

}  // namespace

void validatePersistentFp(const PersistentFpParams& p, const std::string& where) {
  if (p.anchor_radius_m <= 0.0) fail(where, kRoot + ".anchor_radius_m", "must be > 0");
  if (p.anchor_min_points < 1) fail(where, kRoot + ".anchor_min_points", "must be >= 1");
  validateClass(p.car, where, kRoot + ".car");
  validateClass(p.pedestrian, where, kRoot + ".pedestrian");
  validateClass(p.cyclist, where, kRoot + ".cyclist");
}

void applyPersistentFpYaml(const YAML::Node& node, DetectorConfig& cfg, const std::string& where) {
  if (!node.IsMap()) fail(where, kRoot, "expected a map ({enabled: true, ...})");
  PersistentFpParams& p = cfg.profile.persistent_fp;
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    const std::string dotted = kRoot + "." + key;
    if (key == "enabled") {
      try {
        if (!kv.second.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
        cfg.persistent_fp_enabled = kv.second.as<bool>();
      } catch (const YAML::Exception&) {
        fail(where, dotted, "expected true or false");
      }
    } else if (key == "anchor_radius_m") {
      p.anchor_radius_m = number(kv.second, where, dotted);
    } else if (key == "anchor_min_points") {
      const double v = number(kv.second, where, dotted);
      if (v != std::floor(v) || v < 1.0 || v > 1e6)
        fail(where, dotted, "must be a whole number >= 1");
      p.anchor_min_points = static_cast<int>(v);
    } else if (key == "car" || key == "pedestrian" || key == "cyclist") {
      applyClass(kv.second,
                 key == "car"          ? p.car
                 : key == "pedestrian" ? p.pedestrian
                                       : p.cyclist,
                 where, dotted);
    } else {
      fail(where, dotted,
           "unknown key (enabled, anchor_radius_m, anchor_min_points, car, pedestrian, cyclist)");
    }
  }
  validatePersistentFp(p, where);
}

}  // namespace slammot::sim::detail
