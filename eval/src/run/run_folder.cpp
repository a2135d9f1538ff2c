#include "eval/run/run_folder.hpp"

#include <fstream>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace slammot::eval {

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
                         ", ...): a second " + command + " would mix its files with the ones "
                         "there; choose a new folder or pass --force to clear it first");
  if (!isOurs(dir))
    throw RunFolderError(who + ": --force clears only run folders (with results.json, "
                         "run_config.json or " + kRunFolderMarker + "); this one is not, so it "
                         "is left alone");
}

RunFolder::RunFolder(fs::path dir, bool force, const std::string& command) : dir_(std::move(dir)) {
  checkRunFolder(dir_, force, command);
  if (fs::exists(dir_)) {
    for (const fs::path& p : runEntries(dir_)) fs::remove_all(p);
  } else {
    // Remember the top folder this run creates (runs/ of runs/kitti-<time>/), to undo on failure.
    created_top_ = fs::absolute(dir_);
    while (created_top_.has_parent_path() && created_top_.parent_path() != created_top_ &&
           !fs::exists(created_top_.parent_path()))
      created_top_ = created_top_.parent_path();
    fs::create_directories(dir_);
  }
  std::ofstream(dir_ / kRunFolderMarker) << "slammot " << command << " run folder (--force may "
                                         << "clear it)\n";
}

RunFolder::~RunFolder() {
  if (keep_) return;
  // Never throws: error_code overloads only. Anything the failed run wrote is left to look at.
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path name = it->path().filename();
    if (name != kRunFolderMarker && !isSweepJobFile(name)) return;
  }
  if (ec) return;
  fs::remove(dir_ / kRunFolderMarker, ec);
  if (created_top_.empty()) return;
  // Folders this run created, innermost first; remove() of a non-empty one fails harmlessly.
  for (fs::path p = fs::absolute(dir_, ec); !ec && !p.empty(); p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == created_top_) break;
  }
}

}  // namespace slammot::eval
