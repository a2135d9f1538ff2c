#pragma once
// The scenarios committed under scenarios/: every folder with a scenario.yaml.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace slammot::test {

inline std::vector<std::string> committedScenarios() {
  std::vector<std::string> names;
  const std::filesystem::path root = sourceDir() / "scenarios";
  for (const auto& entry : std::filesystem::directory_iterator(root))
    if (entry.is_directory() && std::filesystem::is_regular_file(entry.path() / "scenario.yaml"))
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Test name suffix of a scenario parameter (gtest allows only [A-Za-z0-9_]).
inline std::string scenarioParamName(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace slammot::test
