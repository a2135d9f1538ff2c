// `slammot bench [SCENARIO] [--frames N]`: simulator cost per frame by stage (docs/targets.md).

#include <iostream>
#include <memory>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/bench/bench_command.hpp"

namespace slammot::cli {
namespace {

void setupBench(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench", "Time the simulator per frame (SUMO, scene, rays, GT)");
  auto opts = std::make_shared<driver::BenchOptions>();
  cmd->add_option("scenario", opts->scenario, "Scenario name in scenarios/ or a path to its YAML")
      ->capture_default_str();
  cmd->add_option("--frames", opts->frames, "Stop after N frames (0: the whole scenario)")
      ->check(nonNegative());
  cmd->callback(
      [opts, &exit_code]() { exit_code = driver::benchCommand(*opts, std::cout, std::cerr); });
}

const RegisterCommand kRegister{60, "bench", setupBench};

}  // namespace
}  // namespace slammot::cli
