#pragma once
// The core's configs (TrackerConfig, OdometryConfig, JointConfig) from YAML: the scenario's
// `tracker:`, `odometry:` and `joint:` blocks with `--set tracker.KEY=VALUE` merged in
// (yaml_overrides.hpp), turned into one SlamMotConfig per method (resolved_run.hpp).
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

#include "driver/run/yaml_overrides.hpp"
#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot::driver {

/// The three blocks as nodes, overrides already merged in (an absent block changes nothing).
struct CoreBlocks {
  YamlBlock tracker;
  YamlBlock odometry;
  YamlBlock joint;
};

/// True for "tracker", "odometry" and "joint".
bool isCoreBlock(const std::string& block);
/// The block named `block` (one of isCoreBlock); throws std::invalid_argument for any other.
YamlBlock& coreBlock(CoreBlocks& blocks, const std::string& block);

/// Writes every key of the blocks into `config` (keeping what a block does not name), then
/// validates (validateTrackerConfig, validateOdometryConfig, validateJointConfig). Throws
/// std::invalid_argument starting with `where`, naming the full dotted key: an unknown key
/// ("unknown key 'tracker.betta' (did you mean 'tracker.beta'?)"), a value of the wrong type, a
/// non-finite number, or a value out of range. For ab3dmot, max_reported_misses follows a new
/// ab3dmot.max_age_frames (its own output rule) unless the block sets it too.
void applyCoreSettings(const CoreBlocks& blocks, const std::string& where, SlamMotConfig& config);

/// slamMotConfigFor(method) with the blocks applied.
SlamMotConfig coreConfigFor(PipelineMethod method, const CoreBlocks& blocks,
                            const std::string& where);

/// One selected method with its core config: the method's defaults, the blocks, validated once.
struct MethodSetup {
  PipelineMethod method = PipelineMethod::kConf;
  SlamMotConfig config;
  std::string name() const { return std::string(toString(method)); }
};

/// coreConfigFor each method, in order, with `remove_dynamic_points` (--keep-dynamic-points) set:
/// the configs every runner of a run gets. Errors as applyCoreSettings.
std::vector<MethodSetup> resolveMethods(const std::vector<PipelineMethod>& methods,
                                        const CoreBlocks& blocks, const std::string& where,
                                        bool remove_dynamic_points = true);

}  // namespace slammot::driver
