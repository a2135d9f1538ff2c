#pragma once
// One parser for the YAML blocks the run area reads (overrides, core settings); private to it.

#include <string>

#include <yaml-cpp/yaml.h>

namespace slammot::driver {

/// `text` parsed as a YAML mapping (empty text: an empty mapping). Throws std::invalid_argument
/// "<where>: <what> does not parse: ..." or "<where>: <what> is not a mapping".
YAML::Node parseYamlMapping(const std::string& text, const std::string& where,
                            const std::string& what);

}  // namespace slammot::driver
