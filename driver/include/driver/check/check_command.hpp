#pragma once
// `slammot check [SCENARIO ...|--all] [--junit FILE] [--out DIR]`: runs each scenario shortened to
// its `expected.frames` (one `slammot run` process each, as scripts/measure-expected measures the
// figures; libsumo allows one simulation per process) and checks every method's figures against
// the scenario's `expected:` block (driver/check/expected_figures.hpp). Prints PASS/FAIL per method
// and bound, writes JUnit XML for CI systems.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace slammot::driver {

struct CheckOptions {
  std::vector<std::string> scenarios;  ///< Names in scenarios/ or paths to scenario.yaml.
  bool all = false;                    ///< Every scenario of scenarios/ (not with `scenarios`).
  std::filesystem::path junit;         ///< Non-empty: write JUnit XML here.
  std::filesystem::path out_dir;       ///< Run folders go to <out>/<scenario>/; empty:
                                       ///< runs/check-<time>/.
  std::string binary;                  ///< The slammot executable (empty: this process's).
  bool quiet = false;                  ///< Only the verdict lines of broken bounds and the summary.
};

/// Exit code: 0 every bound holds, 1 a bound is broken or a run failed (the XML is written
/// either way), 2 bad input (no or unknown scenario, a missing or malformed `expected:` block).
int checkCommand(const CheckOptions& options, std::ostream& out, std::ostream& err);

/// The scenario names under sim::scenariosDir() (folders with a scenario.yaml), sorted.
std::vector<std::string> committedScenarioNames();

}  // namespace slammot::driver
