#pragma once
// Overrides applied to a scenario's raw YAML blocks before they are turned into config structs:
// `--detector-override 'forced_gaps: {length_frames: 5}'` (a YAML mapping, deep-merged) and
// `--set detector.forced_gaps.length_frames=5` (one dotted key). Sweeps use them to vary a study
// axis without knowing the config structs.

#include <string>

namespace slammot::driver {

/// Deep-merges the mapping `override_yaml` into the mapping `base_yaml` (maps merge key by key,
/// anything else replaces) and returns the result as YAML text. Throws std::invalid_argument
/// naming `where` when either is not a mapping or does not parse.
std::string mergeYamlOverride(const std::string& base_yaml, const std::string& override_yaml,
                              const std::string& where);

/// Sets the dotted path (`forced_gaps.length_frames`) to `value_yaml` (parsed as YAML, so "5",
/// "pvrcnn", "[1, 2]" all work), creating intermediate maps.
std::string setYamlKey(const std::string& base_yaml, const std::string& dotted_path,
                       const std::string& value_yaml, const std::string& where);

/// One `--set BLOCK.PATH=VALUE`; BLOCK is `detector`, `evaluation` or one of the core's blocks
/// `tracker`, `odometry`, `joint` (core_settings.hpp: the key itself is checked there).
struct SetOverride {
  std::string block;
  std::string path;
  std::string value;
};
/// Throws std::invalid_argument on a missing '=', an empty path or an unknown block.
SetOverride parseSetOverride(const std::string& text);

}  // namespace slammot::driver
