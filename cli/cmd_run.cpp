// `slammot run [SCENARIO] [--method ...] [--seed N] [--out DIR] [--frames N] ...` (docs/cli.md).

#include <iostream>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/run/run_command.hpp"

namespace slammot::cli {
namespace {

void setupRun(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "run", "Simulate a scenario once and run every selected method on the same frame stream");
  auto opts = std::make_shared<driver::RunOptions>();
  auto seed = std::make_shared<std::uint64_t>(0);
  cmd->add_option("scenario", opts->scenario, "Scenario name in scenarios/ or a path to its YAML")
      ->capture_default_str();
  cmd->add_option("--method", opts->methods,
                  "conf|conf-pred|fg3dmot|ab3dmot|separate|all, or a comma list")
      ->capture_default_str();
  auto* seed_opt = cmd->add_option("--seed", *seed,
                                   "Seed of SUMO and the detector (default: the "
                                   "scenario's)")
                       ->check(unsignedInteger());
  cmd->add_option("--out", opts->out_dir, "Run folder (default runs/<scenario>-<time>/)");
  cmd->add_option("--frames", opts->frames, "Stop after N frames (0: the whole scenario)")
      ->check(nonNegative());
  cmd->add_option("--detector-override", opts->detector_overrides,
                  "YAML mapping merged into the scenario's detector: block (repeatable)");
  cmd->add_option(
      "--set", opts->sets,
      "BLOCK.KEY=VALUE, BLOCK one of detector, evaluation, tracker, odometry, joint "
      "(dotted keys such as tracker.beta=20 or tracker.ab3dmot.min_hits=2; repeatable)");
  cmd->add_option("--gap-length", opts->gap_length,
                  "Force gaps of K missed frames for every object (0: none)")
      ->check(nonNegative());
  cmd->add_option("--gap-start", opts->gap_start, "Frame of the first forced gap")
      ->capture_default_str()
      ->check(nonNegative());
  cmd->add_option("--gap-period", opts->gap_period,
                  "Frames between forced-gap starts (0: gap length + 40)")
      ->check(nonNegative());
  cmd->add_flag("--gt-ego", opts->ego_from_gt,
                "Track on ground-truth ego poses instead of LiDAR odometry");
  cmd->add_flag("--keep-dynamic-points", opts->keep_dynamic_points,
                "Odometry keeps the points of detected and tracked objects (paper's X* rows)");
  cmd->add_flag("--tracker-defaults", opts->tracker_defaults,
                "Ignore the scenario's tracker: block (each method's own defaults, as on KITTI)");
  cmd->add_flag("--quiet", opts->quiet, "No progress bar and no table (sweep jobs)");
  cmd->add_flag("--force", opts->force,
                "Clear --out first when it is a non-empty run folder (else it is refused)");
  auto no_report = std::make_shared<bool>(false);
  cmd->add_flag("--no-report", *no_report, "Skip report.html (plots)");
  cmd->callback([opts, seed, seed_opt, no_report, &exit_code]() {
    driver::RunOptions o = *opts;
    if (seed_opt->count() > 0) o.seed = *seed;
    o.report = !*no_report;
    exit_code = driver::runCommand(o, std::cout, std::cerr);
  });
}

const RegisterCommand kRegister{10, "run", setupRun};

}  // namespace
}  // namespace slammot::cli
