// `slammot check [SCENARIO ...|--all] [--junit FILE] [--out DIR]`: the scenarios' `expected:`
// regression blocks as verdicts, exit 1 on a regression (driver/check/check_command.hpp).

#include <iostream>

#include "command_registry.hpp"
#include "driver/check/check_command.hpp"

namespace slammot::cli {
namespace {

void setupCheck(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "check", "Run scenarios against their expected: figures; exit 1 on a regression");
  auto opts = std::make_shared<driver::CheckOptions>();
  auto* names =
      cmd->add_option("scenario", opts->scenarios, "Scenario names or scenario.yaml paths");
  cmd->add_flag("--all", opts->all, "Every scenario of scenarios/")->excludes(names);
  cmd->add_option("--junit", opts->junit, "Write JUnit XML (one testsuite per scenario) here");
  cmd->add_option("--out", opts->out_dir, "Run folders go here (default runs/check-<time>/)");
  cmd->add_flag("--quiet", opts->quiet, "Print only broken bounds and the summary");
  cmd->callback(
      [opts, &exit_code]() { exit_code = driver::checkCommand(*opts, std::cout, std::cerr); });
}

const RegisterCommand kRegister{45, "check", setupCheck};

}  // namespace
}  // namespace slammot::cli
