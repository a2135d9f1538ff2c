#pragma once
// The scenario YAML reader under fuzzing: the input is written as scenario.yaml into a scratch
// folder that also holds the smoke scenario's SUMO net and routes, so that inputs mutated from the
// smoke seed reach the whole loader (net, routes, scene, sensor, blocks). A ScenarioError is the
// expected outcome of bad input; anything else escaping is a bug.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "sim/scenario/scenario.hpp"

namespace slammot::test {

inline const std::filesystem::path& scenarioFuzzDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d =
        fs::temp_directory_path() / ("slammot-fuzz-scenario-" + std::to_string(::getpid()));
    fs::create_directories(d);
    for (const char* f : {"smoke.net.xml", "smoke.rou.xml"})
      fs::copy_file(fs::path(SLAMMOT_SOURCE_DIR) / "scenarios" / "smoke" / f, d / f,
                    fs::copy_options::overwrite_existing);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scenarioFuzzDir(), ec);
    });
    return d;
  }();
  return dir;
}

/// Returns true when the input loaded, false when it was rejected with a ScenarioError.
inline bool fuzzScenarioYaml(std::string_view text) {
  const std::filesystem::path file = scenarioFuzzDir() / "scenario.yaml";
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  try {
    sim::loadScenario(file);
  } catch (const sim::ScenarioError&) {
    return false;
  }
  return true;
}

}  // namespace slammot::test
