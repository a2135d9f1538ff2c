// `slammot fidelity --kitti DIR [--detections DIR] --profile NAME [--scenario S ...] [--out DIR]`
// and `slammot fidelity --transfer --suite RUN... --kitti-results RUN [--out DIR]` (docs/cli.md,
// docs/fidelity.md).

#include <iostream>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/fidelity/fidelity_command.hpp"

namespace slammot::cli {
namespace {

void setupFidelity(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "fidelity",
      "Compare the detector emulator's statistics with real KITTI detections, or "
      "(--transfer) tracker rankings on the bench suite with those on KITTI");
  auto o = std::make_shared<driver::FidelityOptions>();
  cmd->add_option("--kitti", o->kitti_root, "Real KITTI tracking root (label_02, poses, seqmaps)");
  cmd->add_option("--detections", o->detections,
                  "Real detections, <Class>/<seq>.txt (default <kitti>/detections/pointrcnn_val)");
  cmd->add_option("--seqmap", o->seqmap,
                  "Real sequences (default <kitti>/seqmaps/evaluate_tracking.seqmap.val)");
  cmd->add_option("--poses", o->poses,
                  "Real camera poses (default <kitti>/poses_orbslam3_estimated)");
  cmd->add_option("--profile", o->profile, "Emulator detector profile (pvrcnn|pointrcnn|second)");
  cmd->add_option("--scenario", o->scenarios,
                  "Scenario to export (repeatable; default the bench suite)");
  cmd->add_option("--frames", o->frames, "Frames per scenario (0: whole scenario)")
      ->check(nonNegative());
  cmd->add_option("--set", o->detector_sets, "detector.KEY=VALUE for every export (repeatable)");
  cmd->add_option("--classes", o->classes, "Comma list of Car, Pedestrian, Cyclist")
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir, "Output folder (default runs/fidelity-<profile>)");
  cmd->add_flag("--keep-scans", o->keep_scans,
                "Keep the exported scans (OUT/emulator/velodyne*, GBs) after the statistics");
  cmd->add_flag("--transfer", o->transfer, "Kendall tau of tracker rankings, suite vs KITTI");
  cmd->add_option("--suite", o->suite_results, "--transfer: `slammot run` folders or results.json");
  cmd->add_option("--kitti-results", o->kitti_results,
                  "--transfer: `slammot kitti` folder or results.json");
  cmd->callback(
      [o, &exit_code]() { exit_code = driver::fidelityCommand(*o, std::cout, std::cerr); });
}

const RegisterCommand kRegister{55, "fidelity", setupFidelity};

}  // namespace
}  // namespace slammot::cli
