// `slammot sweep STUDY.yaml [--jobs N] [--emit-jobs FILE] [--out DIR]` | `slammot sweep --merge DIR
// [--allow-partial]`.

#include <iostream>

#include "command_registry.hpp"
#include "driver/sweep/sweep_command.hpp"

namespace slammot::cli {
namespace {

void setupSweep(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "sweep", "Run a study (one `slammot run` process per job) and merge the per-run results");
  auto opts = std::make_shared<driver::SweepOptions>();
  auto no_report = std::make_shared<bool>(false);
  auto* study =
      cmd->add_option("study", opts->study, "Study YAML (e.g. scenarios/studies/gaps.yaml)");
  cmd->add_option("--jobs,-j", opts->jobs, "Processes at once")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--emit-jobs", opts->emit_jobs,
                  "Write one command per line (GNU parallel, Slurm array) and run nothing");
  cmd->add_option("--out", opts->out_dir, "Sweep folder (default runs/sweep-<study>-<time>/)");
  auto* merge = cmd->add_option("--merge", opts->merge_dir,
                                "Only merge DIR/job-*/results.json into tables and curves");
  merge->excludes(study);
  cmd->add_flag(
      "--allow-partial", opts->allow_partial,
      "Exit 0 (with a warning) when jobs are missing or failed; without it that is exit 1");
  cmd->add_flag("--quiet", opts->quiet, "No progress bar");
  cmd->add_flag("--no-report", *no_report, "Skip sweep_report.html");
  cmd->callback([opts, no_report, &exit_code]() {
    driver::SweepOptions o = *opts;
    o.report = !*no_report;
    exit_code = driver::sweepCommand(o, std::cout, std::cerr);
  });
}

const RegisterCommand kRegister{40, "sweep", setupSweep};

}  // namespace
}  // namespace slammot::cli
