#pragma once
// The lifecycle of every output folder (`run`, `kitti`, `export`, `sweep`, `check`, `eval
// --out`): the folder is claimed with a marker file saying `"status": "running"`, and the marker
// is rewritten to `"status": "complete"` as the command's very last step. A run that fails or is
// stopped (SIGINT/SIGTERM) rewrites it to "failed" or "interrupted" and removes its .tmp files; a
// run killed with SIGKILL leaves "running". So a folder is complete exactly when its marker says
// so, and `eval` and `sweep --merge` refuse the others (requireCompleteFolder).
// `run` and `kitti` also never write into a folder that already holds other files (a re-run
// would silently mix its files with a stale report), and --force clears only run folders of ours.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace slammot::driver {

/// Refusal to use or clear an --out folder: a usage error (exit 2).
class RunFolderError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// An input folder whose run did not complete (exit 1).
class IncompleteFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The marker (JSON: command, status, pid; "signal" when interrupted), written when the folder is
/// claimed, so that a run that stopped before its first result can still be cleared with --force.
inline constexpr const char* kRunFolderMarker = ".slammot-run";

/// Refuses `dir` (RunFolderError) when it exists and holds anything but the files `slammot sweep`
/// puts in a job folder before the job starts (job.json, log.txt), unless `force`; with `force`,
/// refuses a folder that is not ours (no results.json, run_config.json or marker). Changes
/// nothing: call it while checking the options, before any work.
void checkRunFolder(const std::filesystem::path& dir, bool force, const std::string& command);

/// How a command takes its output folder.
enum class FolderClaim {
  kFresh,  ///< `run`, `kitti`: checkRunFolder; with force, clear all but job.json and log.txt.
  kAsIs,   ///< `export`, `sweep`, `check`, `eval --out`: create if missing, keep what is there.
};

/// Claims `dir` for one command and marks it running. Destroyed without complete(): removes every
/// *.tmp under it and marks it "interrupted" (a stop signal arrived) or "failed"; after a failure
/// (not a stop) a folder that still holds nothing but the marker (and sweep's job files) is
/// removed again, with the parents this run created.
class RunFolder {
 public:
  RunFolder(std::filesystem::path dir, bool force, const std::string& command,
            FolderClaim claim = FolderClaim::kFresh);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// The very last step of a command that succeeded: marks the folder complete.
  void complete();
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::string command_;
  std::filesystem::path created_top_;  ///< Outermost folder this run created; empty: none.
  bool complete_ = false;
};

/// What the nearest marker (in `dir` or the first parent that has one) says.
struct FolderStatus {
  bool has_marker = false;
  std::filesystem::path folder;  ///< Where the marker is.
  std::string command, status;   ///< status: running, complete, failed, interrupted, unknown.
  std::string signal;            ///< For "interrupted": SIGTERM or SIGINT.
  bool complete() const { return !has_marker || status == "complete"; }
};
FolderStatus runFolderStatus(const std::filesystem::path& dir);

/// Why `status` is not complete, in words ("" when complete).
std::string incompleteReason(const FolderStatus& status);

/// Throws IncompleteFolderError naming `what` (e.g. "--results") when `dir` lies in a folder of
/// ours that is not complete. A folder without a marker (foreign data) passes.
void requireCompleteFolder(const std::filesystem::path& dir, const std::string& what);

}  // namespace slammot::driver
