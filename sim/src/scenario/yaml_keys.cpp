#include "yaml_keys.hpp"

#include <map>

#include "sim/scenario/scenario.hpp"

namespace slammot::sim::yaml_keys {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void rejectDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      rejectDuplicateKeys(node[i], file, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string child = path.empty() ? key : path + "." + key;
    if (kv.first.IsScalar()) {
      const auto [prev, fresh] = first_line.emplace(key, kv.first.Mark().line + 1);
      if (!fresh)
        throw ScenarioError(where(file, kv.first) + ": " + child + ": duplicate key '" + key +
                            "' (first on line " + std::to_string(prev->second) + ")");
    }
    rejectDuplicateKeys(kv.second, file, child);
  }
}

}  // namespace slammot::sim::yaml_keys
