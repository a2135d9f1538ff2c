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

namespace slammot::sim {

void rejectDuplicateYamlKeys(const std::string& yaml_text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception&) {
    return;
  }
  yaml_keys::rejectDuplicateKeys(root, where);
}

std::string yamlKeyLocation(const std::filesystem::path& file, const std::string& dotted_key) {
  try {
    YAML::Node node = YAML::LoadFile(file.string());
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = dotted_key.find('.', start);
      const std::string key =
          dotted_key.substr(start, dot == std::string::npos ? dot : dot - start);
      if (!node.IsMap()) return "";
      bool found = false;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
        if (dot == std::string::npos) return yaml_keys::where(file.string(), kv.first);
        node.reset(kv.second);  // rebind the handle; operator= would write into the document
        found = true;
        break;
      }
      if (!found) return "";
      start = dot + 1;
    }
  } catch (const YAML::Exception&) {
    return "";
  }
}

}  // namespace slammot::sim
