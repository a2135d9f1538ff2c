#pragma once
// The edge of a run: the scenario file plus the command line (--set, --seed, --detector-override,
// --gap-*) turned once into typed configs. The overrides merge into the file's YAML blocks (as
// nodes), each block is parsed and validated once here, and each component then gets only its
// own part: the simulator the scenario, the detector emulator its DetectorConfig, the scoring the
// EvalSettings, each method runner its SlamMotConfig. Nothing downstream parses YAML again.
// `slammot run`, `slammot check` and the regression test resolve here; sweeps and `slammot kitti`
// share the core part (resolveMethods, core_settings.hpp).

#include <vector>

#include "driver/run/core_settings.hpp"
#include "driver/run/eval_settings.hpp"
#include "driver/run/run_command.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "sim/detector/detector_config.hpp"
#include "sim/scenario/scenario.hpp"

namespace slammot::sim {
struct ScenarioFile;
}

namespace slammot::driver {

struct ResolvedRun {
  sim::Scenario scenario;  ///< --seed applied.
  sim::DetectorConfig detector;
  EvalSettings evaluation;
  std::vector<MethodSetup> methods;  ///< The --method selection, in order, each config checked.
  /// The blocks after their overrides, kept only to be recorded (run_config.json).
  YamlBlock detector_yaml;
  YamlBlock evaluation_yaml;
  CoreBlocks core;
};

/// Loads `options.scenario` and resolves everything a run needs, before anything runs or is
/// written. Throws std::invalid_argument (sim::ScenarioError for the scenario file itself) naming
/// the option, or the dotted key with its file:line:col when the file holds it.
ResolvedRun resolveRun(const RunOptions& options);
/// As above on a scenario file already loaded (slammot check reads its `expected:` block too).
ResolvedRun resolveRun(const sim::ScenarioFile& file, const RunOptions& options);

}  // namespace slammot::driver
