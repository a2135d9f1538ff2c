#include "driver/run/run_folder.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/run/stop_signal.hpp"
#include "eval/run_paths.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {

namespace {

/// What `slammot sweep` writes into a job folder before it starts the job (the job's record and
/// the log its stdout goes to): not a previous run's output, and never cleared.
bool isSweepJobFile(const fs::path& name) { return name == "job.json" || name == "log.txt"; }

std::vector<fs::path> runEntries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (!isSweepJobFile(e.path().filename())) out.push_back(e.path());
  return out;
}

bool isOurs(const fs::path& dir) {
  for (const char* name : {"results.json", "run_config.json", kRunFolderMarker})
    if (fs::exists(dir / name)) return true;
  return false;
}

void writeMarker(const fs::path& dir, const std::string& command, const std::string& status,
                 int signal = 0) {
  nlohmann::json j = {{"command", command}, {"status", status}, {"pid", ::getpid()}};
  if (signal != 0) j["signal"] = signalName(signal);
  eval::writeFileAtomic(dir / kRunFolderMarker, j.dump() + "\n");
}

/// Removes every *.tmp under `dir` (a write cut short); never throws.
void removeTmpFiles(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> tmp;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".tmp") tmp.push_back(it->path());
  for (const auto& p : tmp) fs::remove(p, ec);
}

}  // namespace

void checkRunFolder(const fs::path& dir, bool force, const std::string& command) {
  const std::string who = "--out " + dir.string();
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw RunFolderError(who + " exists and is not a folder");
  const std::vector<fs::path> entries = runEntries(dir);
  if (entries.empty()) return;
  if (!force)
    throw RunFolderError(who + " is not empty (" + entries.front().filename().string() +
                         ", ...): a second " + command +
                         " would mix its files with the ones "
                         "there; choose a new folder or pass --force to clear it first");
  if (!isOurs(dir))
    throw RunFolderError(who +
                         ": --force clears only run folders (with results.json, "
                         "run_config.json or " +
                         kRunFolderMarker +
                         "); this one is not, so it "
                         "is left alone");
}

RunFolder::RunFolder(fs::path dir, bool force, const std::string& command, FolderClaim claim)
    : dir_(std::move(dir)), command_(command) {
  if (claim == FolderClaim::kFresh) checkRunFolder(dir_, force, command);
  if (fs::exists(dir_)) {
    if (claim == FolderClaim::kFresh)
      for (const fs::path& p : runEntries(dir_)) fs::remove_all(p);
  } else {
    // Remember the top folder this run creates (runs/ of runs/kitti-<time>/), to undo on failure.
    created_top_ = fs::absolute(dir_);
    while (created_top_.has_parent_path() && created_top_.parent_path() != created_top_ &&
           !fs::exists(created_top_.parent_path()))
      created_top_ = created_top_.parent_path();
    fs::create_directories(dir_);
  }
  writeMarker(dir_, command_, "running");
}

void RunFolder::complete() {
  writeMarker(dir_, command_, "complete");
  complete_ = true;
}

RunFolder::~RunFolder() {
  if (complete_) return;
  // Never throws: error_code overloads only. Anything else the failed run wrote is left to look at.
  removeTmpFiles(dir_);
  std::error_code ec;
  bool only_marker = true;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path name = it->path().filename();
    if (name != kRunFolderMarker && !isSweepJobFile(name)) only_marker = false;
  }
  if (ec) return;
  // A stopped run stays to say so, even empty; a failed one that wrote nothing leaves nothing.
  if (!only_marker || stopSignal() != 0) {
    try {
      const int signal = stopSignal();
      writeMarker(dir_, command_, signal != 0 ? "interrupted" : "failed", signal);
    } catch (const std::exception&) {  // the marker still says "running": incomplete either way
      removeTmpFiles(dir_);
    }
    return;
  }
  fs::remove(dir_ / kRunFolderMarker, ec);
  if (created_top_.empty()) return;
  // Folders this run created, innermost first; remove() of a non-empty one fails harmlessly.
  for (fs::path p = fs::absolute(dir_, ec); !ec && !p.empty(); p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == created_top_) break;
  }
}

FolderStatus runFolderStatus(const fs::path& dir) {
  FolderStatus s;
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec); !ec && !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / kRunFolderMarker, ec)) {
      s.has_marker = true;
      s.folder = p;
      std::ifstream in(p / kRunFolderMarker);
      const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
      s.status = j.is_object() ? j.value("status", "unknown") : "unknown";
      s.command = j.is_object() ? j.value("command", "") : "";
      s.signal = j.is_object() ? j.value("signal", "") : "";
      return s;
    }
    if (p == p.parent_path()) break;
  }
  return s;
}

std::string incompleteReason(const FolderStatus& s) {
  if (s.complete()) return "";
  const std::string run = s.command.empty() ? "the run" : "the slammot " + s.command;
  if (s.status == "running")
    return run + " has not finished: it is still running or was killed (marker says \"running\")";
  if (s.status == "interrupted")
    return run + " was stopped by " + (s.signal.empty() ? "a signal" : s.signal);
  if (s.status == "failed") return run + " failed (see its log)";
  return run + " did not record its completion (marker " + kRunFolderMarker + " without a status)";
}

void requireCompleteFolder(const fs::path& dir, const std::string& what) {
  const FolderStatus s = runFolderStatus(dir);
  if (s.complete()) return;
  throw IncompleteFolderError(what + " " + dir.string() + " is in an incomplete run folder (" +
                              s.folder.string() + "): " + incompleteReason(s) +
                              "; its files may be partial. Rerun it (--force clears it)");
}

}  // namespace slammot::driver
