// The `slammot` CLI (docs/cli.md): run | export | kitti | sweep | check | eval | fidelity | bench.
// Exit codes (README "Exit codes"): 0 done, 1 input or runtime error, 2 usage or configuration.

#include <algorithm>
#include <exception>
#include <iostream>
#include <iterator>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/command_errors.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/version.hpp"

namespace slammot::cli {

std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

}  // namespace slammot::cli

int main(int argc, char** argv) {
  using namespace slammot::cli;
  namespace driver = slammot::driver;
  driver::installStopHandlers();  // SIGINT/SIGTERM: exit 128 + signal, folders marked
  CLI::App app{
      "Conf SLAMMOT bench: LiDAR SLAM + multi-object tracking on simulated and KITTI data"};
  app.set_version_flag("--version", driver::version());
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 done, 1 input or runtime error, 2 usage or configuration error, "
      "130/143 stopped by SIGINT/SIGTERM (the output folder is marked incomplete).");
  int exit_code = kExitDone;
  // The registry is plumbing, not logic: sorted for --help, each entry adds its subcommand.
  auto& registry = commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  std::for_each(registry.begin(), registry.end(),
                [&](CommandEntry& entry) { entry.setup(app, exit_code); });
  std::vector<std::string> names;
  std::transform(registry.begin(), registry.end(), std::back_inserter(names),
                 [](const CommandEntry& entry) { return entry.name; });
  const std::string unknown = driver::unknownCommandMessage(argc, argv, names);
  if (!unknown.empty()) {
    std::cerr << unknown;
    return kExitUsageError;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and succeed; every other parse error is a usage error (CLI11's
    // own codes, 101-113, are not part of the contract).
    const int code = app.exit(e);
    return code == 0 ? kExitDone : kExitUsageError;
  } catch (const std::exception& e) {
    std::cerr << "slammot: error: " << e.what() << "\n";
    return driver::isConfigurationError(e) ? kExitUsageError
                                           : driver::failureExitCode(kExitInputError);
  }
  return exit_code;
}
