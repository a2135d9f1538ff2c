#pragma once
// The core's configs (TrackerConfig, OdometryConfig, JointConfig) from YAML: the scenario's
// `tracker:`, `odometry:` and `joint:` blocks and `--set tracker.KEY=VALUE` (yaml_overrides.hpp).
// The blocks apply on top of each method's defaults (slamMotConfigFor), key by key:
//
//   tracker:
//     beta: 20
//     detection_noise: {sigma_along_ray_m: 0.4}
//     ab3dmot: {min_hits: 2}          # the ab3dmot baseline's own parameters
//   odometry: {voxel_size_m: 0.8}
//   joint: {window_keyframes: 10}
//
// Field names are the structs' member names; `tracker.method` and `odometry.remove_dynamic` are
// not settable (--method, --keep-dynamic-points).

#include <string>
#include <vector>

#include "eval/run/yaml_overrides.hpp"
#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot::eval {

/// Raw YAML text of the three blocks ("" = no change), overrides already merged in.
struct CoreSettingsYaml {
  std::string tracker_yaml;
  std::string odometry_yaml;
  std::string joint_yaml;
};

/// True for "tracker", "odometry" and "joint".
bool isCoreBlock(const std::string& block);
/// The text of `block` (one of isCoreBlock); throws std::invalid_argument for any other.
std::string& coreBlockYaml(CoreSettingsYaml& settings, const std::string& block);

/// Writes every key of the blocks into `config` (keeping what a block does not name), then
/// validates (validateTrackerConfig, validateOdometryConfig, validateJointConfig). Throws
/// std::invalid_argument starting with `where`, naming the full dotted key: an unknown key
/// ("unknown key 'tracker.betta' (did you mean 'tracker.beta'?)"), a value of the wrong type, a
/// non-finite number, or a value out of range. For ab3dmot, max_reported_misses follows a new
/// ab3dmot.max_age_frames (its own output rule) unless the block sets it too.
void applyCoreSettings(const CoreSettingsYaml& settings, const std::string& where,
                       SlamMotConfig& config);

/// Writes one `--set tracker.KEY=VALUE` (or odometry./joint.) into its block's YAML; `where`
/// names it in a parse error. Checked by applyCoreSettings / checkCoreSettings.
void setCoreKey(CoreSettingsYaml& settings, const SetOverride& set, const std::string& where);

/// slamMotConfigFor(method) with the settings applied.
SlamMotConfig coreConfigFor(PipelineMethod method, const CoreSettingsYaml& settings,
                            const std::string& where);

/// Applies the settings to the defaults of each method named (pipeline names; every method when
/// empty) and discards the result: the check that runs before anything is written.
void checkCoreSettings(const CoreSettingsYaml& settings, const std::vector<std::string>& methods,
                       const std::string& where);

}  // namespace slammot::eval
