// `slammot export SCENARIO --out DIR [--sequence 0000] [--frames N] [--seed N] [--profile P]
// [--set detector.K=V]` (docs/cli.md).

#include <iostream>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/export/kitti_export.hpp"

namespace slammot::cli {
namespace {

void setupExport(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("export", "Write a simulated run as a KITTI tracking dataset");
  auto opts = std::make_shared<driver::ExportOptions>();
  auto seed = std::make_shared<std::uint64_t>(0);
  cmd->add_option("scenario", opts->scenario, "Scenario name in scenarios/ or a path to its YAML")
      ->required();
  cmd->add_option("--out", opts->out_dir, "Dataset root (velodyne/, label_02/, calib/, poses/)")
      ->required();
  cmd->add_option("--sequence", opts->sequence, "Sequence name")->capture_default_str();
  cmd->add_option("--frames", opts->frames, "Stop after N frames (0: the whole scenario)")
      ->check(nonNegative());
  cmd->add_option("--profile", opts->profile,
                  "Detector profile (pvrcnn|pointrcnn|second; default: "
                  "the scenario's)");
  cmd->add_option("--set", opts->detector_sets, "detector.KEY=VALUE override (repeatable)");
  auto* seed_opt =
      cmd->add_option("--seed", *seed, "Seed (default: the scenario's)")->check(unsignedInteger());
  cmd->callback([opts, seed, seed_opt, &exit_code]() {
    driver::ExportOptions o = *opts;
    if (seed_opt->count() > 0) o.seed = *seed;
    driver::exportKittiDataset(o, std::cout);
    exit_code = 0;
  });
}

const RegisterCommand kRegister{20, "export", setupExport};

}  // namespace
}  // namespace slammot::cli
