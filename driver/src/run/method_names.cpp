#include "driver/run/method_names.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace slammot::driver {

const std::vector<PipelineMethod>& allMethods() { return allPipelineMethods(); }

std::vector<std::string> methodNames(const std::vector<PipelineMethod>& methods) {
  std::vector<std::string> out;
  for (const PipelineMethod m : methods) out.emplace_back(toString(m));
  return out;
}

const std::vector<std::string>& allMethodNames() {
  static const std::vector<std::string> names = methodNames(allMethods());
  return names;
}

bool isMethodName(const std::string& name) { return parsePipelineMethod(name).has_value(); }

std::vector<PipelineMethod> parseMethodSelection(const std::string& text) {
  if (text == "all") return allMethods();
  std::vector<PipelineMethod> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "all") return allMethods();
    const auto method = parsePipelineMethod(item);
    if (!method) {
      std::string valid;
      for (const auto& n : allMethodNames()) valid += (valid.empty() ? "" : "|") + n;
      throw std::invalid_argument("unknown method '" + item + "' (expected " + valid + "|all)");
    }
    if (std::find(out.begin(), out.end(), *method) == out.end()) out.push_back(*method);
  }
  if (out.empty()) throw std::invalid_argument("empty --method selection");
  return out;
}

}  // namespace slammot::driver
