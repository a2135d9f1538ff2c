#include "driver/fidelity/fidelity_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "driver/export/kitti_export.hpp"
#include "driver/report/report.hpp"
#include "driver/sweep/process_pool.hpp"
#include "eval/run_paths.hpp"
#include "sim/detector/detector_profile.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

fs::path scriptPath() {
  if (const char* env = std::getenv("SLAMMOT_FIDELITY_SCRIPT")) return env;
  return fs::path(SLAMMOT_SOURCE_DIR) / "scripts" / "fidelity" / "cli.py";
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void requireDir(const fs::path& p, const std::string& what) {
  if (!fs::is_directory(p))
    throw std::invalid_argument(what + " " + p.string() + " is not a directory");
}

/// Runs cli.py with `args`; its stdout+stderr go to <out>/<log_name>. On success returns the
/// markdown it wrote (<out>/<md_name>); else throws naming the log and its last lines.
std::string runScript(const std::vector<std::string>& args, const fs::path& out_dir,
                      const std::string& log_name, const std::string& md_name) {
  const std::string python = reportPythonPath();
  const fs::path script = scriptPath();
  if (access(python.c_str(), X_OK) != 0)
    throw std::runtime_error("fidelity: " + python + " not found");
  if (!fs::exists(script)) throw std::runtime_error("fidelity: " + script.string() + " not found");
  std::vector<std::string> argv{python, script.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path log = out_dir / log_name;
  const int rc = runProcessPool({ProcessSpec{argv, log}}, 1).front();
  if (rc != 0) {
    const std::string text = readText(log);
    const std::size_t from = text.size() > 600 ? text.size() - 600 : 0;
    throw std::runtime_error("fidelity: " + script.string() + " failed (exit " +
                             std::to_string(rc) + "), see " + log.string() + ":\n" +
                             text.substr(from));
  }
  return readText(out_dir / md_name);
}

/// Exports every scenario (sequence 0000, 0001, ...) and writes the root's seqmap of them all.
void exportScenarios(const FidelityOptions& o, const fs::path& root, std::ostream& log) {
  fs::remove_all(root);
  std::string seqmap;
  for (std::size_t i = 0; i < o.scenarios.size(); ++i) {
    char seq[24];
    std::snprintf(seq, sizeof seq, "%04zu", i);
    ExportOptions e;
    e.scenario = o.scenarios[i];
    e.out_dir = root;
    e.sequence = seq;
    e.frames = o.frames;
    e.profile = o.profile;
    e.detector_sets = o.detector_sets;
    const ExportSummary s = exportKittiDataset(e, log);
    char line[64];
    std::snprintf(line, sizeof line, "%s empty 000000 %06d\n", seq, s.frames);
    seqmap += line;
  }
  // Each export wrote only its own sequence.
  eval::writeFileAtomic(root / "evaluate_tracking.seqmap", seqmap);
}

int statistics(FidelityOptions o, const fs::path& out_dir, std::ostream& out, std::ostream& log) {
  if (o.profile.empty())
    throw std::invalid_argument("fidelity: --profile is required (or --transfer)");
  sim::detectorProfileByName(o.profile);  // names the valid profiles when it is not one
  if (o.kitti_root.empty()) throw std::invalid_argument("fidelity: --kitti is required");
  requireDir(o.kitti_root / "label_02", "fidelity: --kitti: label_02");
  if (o.detections.empty()) o.detections = o.kitti_root / "detections" / "pointrcnn_val";
  if (o.seqmap.empty()) o.seqmap = o.kitti_root / "seqmaps" / "evaluate_tracking.seqmap.val";
  if (o.poses.empty()) o.poses = o.kitti_root / "poses_orbslam3_estimated";
  requireDir(o.detections, "fidelity: --detections");
  requireDir(o.poses, "fidelity: --poses");
  if (!fs::is_regular_file(o.seqmap))
    throw std::invalid_argument("fidelity: --seqmap " + o.seqmap.string() + " not found");
  if (o.scenarios.empty()) o.scenarios = fidelitySuite();
  const fs::path emulator = out_dir / "emulator";
  exportScenarios(o, emulator, log);
  std::vector<std::string> args{"stats",
                                "--real-root",
                                o.kitti_root.string(),
                                "--real-detections",
                                o.detections.string(),
                                "--real-poses",
                                o.poses.string(),
                                "--real-seqmap",
                                o.seqmap.string(),
                                "--real-detector",
                                detectorNameOf(o.detections),
                                "--emulator-root",
                                emulator.string(),
                                "--profile",
                                o.profile,
                                "--classes",
                                o.classes,
                                "--out",
                                out_dir.string()};
  for (const auto& s : o.scenarios) args.insert(args.end(), {"--scenario", s});
  out << runScript(args, out_dir, "fidelity.log", "fidelity.md");
  if (!o.keep_scans) {
    for (const char* scans : {"velodyne", "velodyne_point_times"}) fs::remove_all(emulator / scans);
  }
  out << "fidelity: wrote " << (out_dir / "fidelity.json").string() << ", report.html\n";
  return 0;
}

int transfer(const FidelityOptions& o, const fs::path& out_dir, std::ostream& out) {
  if (o.suite_results.empty())
    throw std::invalid_argument("fidelity --transfer: --suite RUN... is required");
  if (o.kitti_results.empty())
    throw std::invalid_argument("fidelity --transfer: --kitti-results RUN is required");
  std::vector<std::string> args{"transfer", "--kitti",        o.kitti_results.string(),
                                "--out",    out_dir.string(), "--suite"};
  for (const auto& p : o.suite_results) args.push_back(p.string());
  out << runScript(args, out_dir, "transfer.log", "transfer.md");
  out << "fidelity: wrote " << (out_dir / "transfer.json").string() << ", report.html\n";
  return 0;
}

}  // namespace

std::vector<std::string> fidelitySuite() {
  return {"intersection-occlusion", "smoke",      "multilane-trucks",
          "parked-street",          "roundabout", "dense-grid"};
}

std::string detectorNameOf(const fs::path& detections) {
  std::string name =
      (detections.has_filename() ? detections : detections.parent_path()).filename().string();
  return name.substr(0, name.find('_'));
}

int fidelityCommand(const FidelityOptions& options, std::ostream& out, std::ostream& log) {
  if (options.frames < 0) throw std::invalid_argument("fidelity: --frames must be >= 0");
  const fs::path out_dir =
      !options.out_dir.empty()
          ? options.out_dir
          : fs::path("runs") /
                ("fidelity-" + (options.transfer ? std::string("transfer") : options.profile));
  fs::create_directories(out_dir);
  return options.transfer ? transfer(options, out_dir, out)
                          : statistics(options, out_dir, out, log);
}

}  // namespace slammot::driver
