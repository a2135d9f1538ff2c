#include "driver/run/method_names.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace slammot::driver {

const std::vector<std::string>& allMethodNames() {
  static const std::vector<std::string> names{"conf", "conf-pred", "fg3dmot", "ab3dmot",
                                              "separate"};
  return names;
}

bool isMethodName(const std::string& name) {
  const auto& names = allMethodNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> parseMethodSelection(const std::string& text) {
  if (text == "all") return allMethodNames();
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "all") return allMethodNames();
    if (!isMethodName(item)) {
      std::string valid;
      for (const auto& n : allMethodNames()) valid += (valid.empty() ? "" : "|") + n;
      throw std::invalid_argument("unknown method '" + item + "' (expected " + valid + "|all)");
    }
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  if (out.empty()) throw std::invalid_argument("empty --method selection");
  return out;
}

}  // namespace slammot::driver
