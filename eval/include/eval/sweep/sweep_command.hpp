#pragma once
// `slammot sweep STUDY.yaml [--jobs N] [--emit-jobs FILE] [--out DIR]` and
// `slammot sweep --merge DIR`.

#include <filesystem>
#include <iosfwd>
#include <string>

namespace slammot::eval {

struct SweepOptions {
  std::string study;                    ///< Study YAML path (not with merge_dir).
  int jobs = 1;                         ///< Local processes at once.
  std::filesystem::path emit_jobs;      ///< Non-empty: write the job list here, run nothing.
  std::filesystem::path merge_dir;      ///< Non-empty: only merge this sweep folder.
  std::filesystem::path out_dir;        ///< Empty: runs/sweep-<study>-<time>/.
  std::string binary;                   ///< The slammot executable (empty: this process's).
  bool report = true;                   ///< sweep_report.html with the curves.
  bool quiet = false;
};

/// Returns the exit code: 0 ok, 1 a job or the merge failed (what merged is still written),
/// 2 bad input.
int sweepCommand(const SweepOptions& options, std::ostream& out, std::ostream& err);

/// Merges `dir` and writes sweep_runs.csv, sweep_curve.csv (and the report); returns the table.
std::string mergeAndWrite(const std::filesystem::path& dir, bool report, std::ostream& err);

}  // namespace slammot::eval
