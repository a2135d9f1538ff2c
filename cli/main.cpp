// The `slammot` CLI (docs/cli.md): run | export | kitti | eval | sweep | bench.
// Exit codes (README "Exit codes"): 0 done, 1 input or runtime error, 2 usage or configuration.

#include <algorithm>
#include <cstring>
#include <exception>
#include <iostream>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "eval/run/stop_signal.hpp"
#include "eval/version.hpp"
#include "sim/scenario/scenario.hpp"
#include "eval/run/edit_distance.hpp"

namespace slammot::cli {

std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

namespace {

/// CLI11 alone says "A subcommand is required" for `slammot evl`; name the word, the closest
/// command and the list instead.
bool reportUnknownCommand(int argc, char** argv, const std::vector<CommandEntry>& registry) {
  if (argc >= 2 && argv[1][0] == '-') return false;
  const std::string word = argc >= 2 ? argv[1] : "";
  std::string list, best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& entry : registry) {
    if (entry.name == word) return false;
    list += (list.empty() ? "" : ", ") + entry.name;
    const std::size_t d = eval::editDistance(word, entry.name);
    if (!word.empty() && d < best_d) best_d = d, best = entry.name;
  }
  if (word.empty())
    std::cerr << "slammot: error: no command given\n";
  else
    std::cerr << "slammot: error: unknown command '" << word << "'"
              << (best.empty() ? "" : " (did you mean '" + best + "'?)") << "\n";
  std::cerr << "slammot: commands: " << list << " (slammot --help)\n";
  return true;
}

}  // namespace
}  // namespace slammot::cli

int main(int argc, char** argv) {
  using namespace slammot::cli;
  slammot::eval::installStopHandlers();  // SIGINT/SIGTERM: exit 128 + signal, folders marked
  CLI::App app{"Conf SLAMMOT bench: LiDAR SLAM + multi-object tracking on simulated and KITTI data"};
  app.set_version_flag("--version", slammot::eval::version());
  app.require_subcommand(1);
  app.footer("Exit codes: 0 done, 1 input or runtime error, 2 usage or configuration error, "
             "130/143 stopped by SIGINT/SIGTERM (the output folder is marked incomplete).");
  int exit_code = kExitDone;
  auto& registry = commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (auto& entry : registry) entry.setup(app, exit_code);
  if (reportUnknownCommand(argc, argv, registry)) return kExitUsageError;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and succeed; every other parse error is a usage error (CLI11's
    // own codes, 101-113, are not part of the contract).
    const int code = app.exit(e);
    return code == 0 ? kExitDone : kExitUsageError;
  } catch (const slammot::sim::ScenarioError& e) {  // a scenario file is configuration
    std::cerr << "slammot: error: " << e.what() << "\n";
    return kExitUsageError;
  } catch (const std::invalid_argument& e) {
    std::cerr << "slammot: error: " << e.what() << "\n";
    return kExitUsageError;
  } catch (const std::exception& e) {
    std::cerr << "slammot: error: " << e.what() << "\n";
    return slammot::eval::failureExitCode(kExitInputError);
  }
  return exit_code;
}
