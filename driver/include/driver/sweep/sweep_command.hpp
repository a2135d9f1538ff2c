#pragma once
// `slammot sweep STUDY.yaml [--jobs N] [--emit-jobs FILE] [--out DIR]` and
// `slammot sweep --merge DIR`.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace slammot::driver {

struct SweepOptions {
  std::string study;                ///< Study YAML path (not with merge_dir).
  int jobs = 1;                     ///< Local processes at once.
  std::filesystem::path emit_jobs;  ///< Non-empty: write the job list here, run nothing.
  std::filesystem::path merge_dir;  ///< Non-empty: only merge this sweep folder.
  std::filesystem::path out_dir;    ///< Empty: runs/sweep-<study>-<time>/.
  std::string binary;               ///< The slammot executable (empty: this process's).
  bool report = true;               ///< sweep_report.html with the curves.
  bool quiet = false;
  /// Merge even when jobs are missing or failed: exit 0 with a warning instead of 1.
  bool allow_partial = false;
};

/// Returns the exit code: 0 ok, 1 a job failed or is missing (unless allow_partial) or the merge
/// failed (what merged is still written), 2 bad input.
int sweepCommand(const SweepOptions& options, std::ostream& out, std::ostream& err);

struct MergeOutcome {
  std::string table;                 ///< The terminal table.
  std::vector<std::string> missing;  ///< One line per missing or failed job, saying why.
};

/// Merges `dir` and writes sweep_runs.csv, sweep_curve.csv (and the report).
MergeOutcome mergeAndWrite(const std::filesystem::path& dir, bool report, std::ostream& err);

}  // namespace slammot::driver
