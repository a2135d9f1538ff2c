// The `slammot` CLI (DESIGN 7): run | export | kitti | eval | sweep | bench.

#include <algorithm>
#include <exception>
#include <iostream>

#include "command_registry.hpp"
#include "eval/version.hpp"

namespace slammot::cli {

std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

}  // namespace slammot::cli

int main(int argc, char** argv) {
  using slammot::cli::commandRegistry;
  CLI::App app{"Conf SLAMMOT bench: LiDAR SLAM + multi-object tracking on simulated and KITTI data"};
  app.set_version_flag("--version", slammot::eval::version());
  app.require_subcommand(1);
  int exit_code = 0;
  auto& registry = commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (auto& entry : registry) entry.setup(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "slammot: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
