#pragma once
// The --out lifecycle of `slammot run` and `slammot kitti`: a run never writes into a folder that
// already holds other files (a re-run would silently mix its files with a stale report, plots or
// other methods' folders), and --force clears only folders that are run folders of ours.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace slammot::eval {

/// Refusal to use or clear an --out folder: a usage error (exit 2).
class RunFolderError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Marker written into every run folder as soon as it is claimed, so that a run that stopped
/// before its first result can still be cleared with --force.
inline constexpr const char* kRunFolderMarker = ".slammot-run";

/// Refuses `dir` (RunFolderError) when it exists and holds anything but the files `slammot sweep`
/// puts in a job folder before the job starts (job.json, log.txt), unless `force`; with `force`,
/// refuses a folder that is not ours (no results.json, run_config.json or marker). Changes
/// nothing: call it while checking the options, before any work.
void checkRunFolder(const std::filesystem::path& dir, bool force, const std::string& command);

/// Claims `dir` for one run: checkRunFolder, then (with `force`) removes its contents except
/// job.json and log.txt, creates it and writes the marker. If the run fails (destroyed without
/// keep()), a folder that still holds nothing but the marker is removed again, with the parents
/// this run created.
class RunFolder {
 public:
  RunFolder(std::filesystem::path dir, bool force, const std::string& command);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  void keep() { keep_ = true; }
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path created_top_;  ///< Outermost folder this run created; empty: none.
  bool keep_ = false;
};

}  // namespace slammot::eval
