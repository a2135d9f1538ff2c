#pragma once
// `slammot run`: scenario -> simulator -> detector -> every selected method (lockstep, one
// simulation) -> evaluation -> run folder (results.json, CSV tables, report.html) + terminal table.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace slammot::driver {

struct RunOptions {
  std::string scenario = "intersection-occlusion";  ///< Name in scenarios/ or a path.
  std::string methods = "all";                      ///< --method selection.
  std::optional<std::uint64_t> seed;                ///< Overrides the scenario's (SUMO + detector).
  std::filesystem::path out_dir;                    ///< Empty: runs/<scenario>-<time>/.
  int frames = 0;                                   ///< > 0: stop after this many frames.
  std::vector<std::string> detector_overrides;      ///< YAML mappings merged into `detector:`.
  std::vector<std::string> sets;                    ///< BLOCK.KEY=VALUE (yaml_overrides.hpp).
  int gap_length = 0;        ///< > 0: forced gaps of this many frames for every object ...
  int gap_start = 30;        ///< ... the first starting at this frame ...
  int gap_period = 0;        ///< ... then every this many frames (0: gap_length + 40).
  bool ego_from_gt = false;  ///< Track on ground-truth ego poses instead of LiDAR odometry.
  /// The odometry keeps the points of detected/tracked objects (the paper's X* rows).
  bool keep_dynamic_points = false;
  /// Ignore the scenario file's `tracker:` block: every method runs its own default tracker, as
  /// `slammot kitti` does (a scenario's block applies to every method; --set still applies).
  bool tracker_defaults = false;
  bool quiet = false;  ///< No progress bar and no table (sweep jobs).
  bool report = true;  ///< Make report.html (needs /usr/bin/python3 for the plots).
  bool force = false;  ///< Clear a non-empty run folder first (run_folder.hpp).
};

/// Runs and writes everything; returns the process exit code (0 ok, 1 failure, 2 bad input).
/// Messages go to `out` (table) and `err` (progress, warnings, errors). A non-empty run folder is
/// refused (exit 2) unless `force` (run_folder.hpp); files are written atomically, so a failure
/// never leaves a half-written one.
int runCommand(const RunOptions& options, std::ostream& out, std::ostream& err);

/// The forced-gap list for --gap-length (YAML `forced_gaps:` value) over `frame_count` frames.
std::string forcedGapsYaml(int gap_length, int gap_start, int gap_period, int frame_count);

}  // namespace slammot::driver
