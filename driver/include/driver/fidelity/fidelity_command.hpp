#pragma once
// `slammot fidelity` (issue 20, items 4 and 5; docs/fidelity.md). Statistics mode exports each
// scenario with the chosen detector profile into <out>/emulator/ (a KITTI tracking root, one
// sequence per scenario), then runs scripts/fidelity/cli.py over that root and the real one:
// the same statistics on both, side by side with bootstrap tolerances and verdicts
// (<out>/fidelity.json, fidelity.md, report.html). Transfer mode ranks the four trackers on
// `slammot run` results and on a `slammot kitti` replay and reports Kendall's tau
// (<out>/transfer.json, transfer.md, report.html).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace slammot::driver {

struct FidelityOptions {
  std::filesystem::path kitti_root;        ///< Real KITTI tracking root (label_02, ...).
  std::filesystem::path detections;        ///< Empty: <kitti>/detections/pointrcnn_val.
  std::filesystem::path seqmap;            ///< Empty: <kitti>/seqmaps/evaluate_tracking.seqmap.val.
  std::filesystem::path poses;             ///< Empty: <kitti>/poses_orbslam3_estimated.
  std::string profile;                     ///< Detector profile of the emulator side.
  std::vector<std::string> scenarios;      ///< Empty: the bench suite (fidelitySuite()).
  std::vector<std::string> detector_sets;  ///< detector.KEY=VALUE, applied to every export.
  std::string classes = "Car,Pedestrian,Cyclist";
  int frames = 0;  ///< Per scenario (0: whole scenario).
  /// Keep the exported scans (<out>/emulator/velodyne*, ~3.5 GB for the suite) after the
  /// statistics have read them; by default they are removed, the rest of the export kept.
  bool keep_scans = false;
  std::filesystem::path out_dir;  ///< Empty: runs/fidelity-<profile>.
  bool transfer = false;
  std::vector<std::filesystem::path>
      suite_results;                    ///< --transfer: `slammot run` folders or results.json.
  std::filesystem::path kitti_results;  ///< --transfer: `slammot kitti` folder or results.json.
};

/// The bench suite's scenarios (the simulated-scenario table of eval/BENCHMARKS.md).
std::vector<std::string> fidelitySuite();

/// The real detector a detections folder holds: its name up to the first '_' (pointrcnn_val ->
/// pointrcnn); the profile of that name is the one fitted to it.
std::string detectorNameOf(const std::filesystem::path& detections);

/// Runs the command; the table goes to `out`, progress to `log`. Returns the exit code (0 also
/// when rows fail: verdicts are results). Throws std::invalid_argument on bad options.
int fidelityCommand(const FidelityOptions& options, std::ostream& out, std::ostream& log);

}  // namespace slammot::driver
