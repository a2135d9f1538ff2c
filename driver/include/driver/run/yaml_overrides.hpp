#pragma once
// Overrides applied to a scenario's YAML blocks (as nodes) before they are turned into config
// structs: `--detector-override 'forced_gaps: {length_frames: 5}'` (a YAML mapping, deep-merged)
// and `--set detector.forced_gaps.length_frames=5` (one dotted key). Sweeps use them to vary a
// study axis without knowing the config structs.

#include <string>

#include <yaml-cpp/yaml.h>

namespace slammot::driver {

/// One block of the configuration (`detector:`, `evaluation:`, `tracker:`, ...) with the
/// overrides merged in. The parsers take `node`; the text is only recorded (run_config.json).
struct YamlBlock {
  YAML::Node node{YAML::NodeType::Undefined};  ///< Undefined: no such block (the defaults).
  bool overridden = false;                     ///< An override was merged in.
  /// The block as run_config.json records it: "" when absent, the file's block emitted, or once
  /// overridden the merged mapping emitted with a newline (the text the recorded runs show).
  std::string recordedText() const;
};

/// `root[key]` of a scenario file as a block, cloned: overrides leave the file's nodes alone.
YamlBlock fileBlock(const YAML::Node& root, const std::string& key);

/// Deep-merges the mapping `override_yaml` into the block (maps merge key by key, anything else
/// replaces). Throws std::invalid_argument naming `where` when either is not a mapping or the
/// override does not parse.
void mergeYamlOverride(YamlBlock& block, const std::string& override_yaml,
                       const std::string& where);

/// Sets the dotted path (`forced_gaps.length_frames`) to `value_yaml` (parsed as YAML, so "5",
/// "pvrcnn", "[1, 2]" all work), creating intermediate maps.
void setYamlKey(YamlBlock& block, const std::string& dotted_path, const std::string& value_yaml,
                const std::string& where);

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
