#pragma once
// Subcommands register themselves here (one cli/cmd_<name>.cpp each), so adding a command touches
// no shared file.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace slammot::cli {

/// Called once with the top-level app; adds a subcommand and its callback. The callback returns
/// the process exit code through `exit_code`.
using CommandSetup = std::function<void(CLI::App& app, int& exit_code)>;

struct CommandEntry {
  int order;  ///< Position in --help.
  std::string name;
  CommandSetup setup;
};

std::vector<CommandEntry>& commandRegistry();

/// Static registrar: `static const RegisterCommand kReg{10, "run", setupRun};` in a cmd_*.cpp.
struct RegisterCommand {
  RegisterCommand(int order, std::string name, CommandSetup setup) {
    commandRegistry().push_back({order, std::move(name), std::move(setup)});
  }
};

}  // namespace slammot::cli
