#include "driver/run/run_command.hpp"

#include <ctime>
#include <ostream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "driver/map/static_map_pcd.hpp"
#include "driver/report/report.hpp"
#include "driver/run/method_evaluation.hpp"
#include "driver/run/progress_bar.hpp"
#include "driver/run/resolved_run.hpp"
#include "driver/run/results_table.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/run_loop.hpp"
#include "driver/run/run_outputs.hpp"
#include "driver/run/sim_frame_source.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/version.hpp"
#include "eval/run_paths.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

nlohmann::json runConfigJson(const RunOptions& o, const ResolvedRun& in, std::size_t frames) {
  std::vector<std::string> methods;
  for (const MethodSetup& m : in.methods) methods.push_back(m.name());
  return {{"schema_version", kJsonSchemaVersion},
          {"scenario", in.scenario.name},
          {"scenario_description", in.scenario.description},
          {"version", version()},
          {"scenario_file", in.scenario.file.string()},
          {"seed", in.scenario.seed},
          {"methods", methods},
          {"frames", frames},
          {"ego", o.ego_from_gt ? "ground_truth" : "lidar_odometry"},
          {"dynamic_point_removal", !o.keep_dynamic_points},
          {"tracker_defaults", o.tracker_defaults},
          {"detector_overrides", o.detector_overrides},
          {"sets", o.sets},
          {"gap_length", o.gap_length},
          {"detector_yaml", in.detector_yaml.recordedText()},
          {"evaluation_yaml", in.evaluation_yaml.recordedText()},
          {"tracker_yaml", in.core.tracker.recordedText()},
          {"odometry_yaml", in.core.odometry.recordedText()},
          {"joint_yaml", in.core.joint.recordedText()}};
}

/// One static map (every method's odometry builds the same one), moved by the known start into
/// the scenario's world frame like the trajectories; the method that built it, or "".
std::string writeStaticMap(const fs::path& dir, const RunRecord& record,
                           const std::vector<std::unique_ptr<MethodRunner>>& runners) {
  for (std::size_t i = 0; i < runners.size(); ++i) {
    std::vector<Eigen::Vector3f> map = runners[i]->staticMap();
    if (map.empty()) continue;
    const Eigen::Isometry3f T = knownStartAlignment(record, record.methods[i]).cast<float>();
    for (Eigen::Vector3f& p : map) p = T * p;
    writeStaticMapPcd(dir / "static_map.pcd", map);
    return runners[i]->name();
  }
  return "";
}

/// Every selected method in lockstep over one simulation.
RunRecord simulate(const RunOptions& o, const ResolvedRun& in,
                   std::vector<std::unique_ptr<MethodRunner>>& runners) {
  for (const MethodSetup& m : in.methods) runners.push_back(makeMethodRunner(m, o.ego_from_gt));
  auto poses = o.ego_from_gt ? makeGroundTruthPoseStage() : nullptr;
  auto source = makeSimFrameSource(in.scenario, in.detector);
  ProgressBar bar("run " + in.scenario.name, "frames", !o.quiet);
  RunRecord record = runLockstep(*source, poses.get(), runners, o.frames,
                                 [&bar](int done, int total) { bar.update(done, total); });
  bar.finish();
  if (record.frameCount() == 0) throw std::runtime_error("the simulation produced no frame");
  record.stream.scenario = in.scenario.name;
  record.stream.seed = in.scenario.seed;
  return record;
}

/// Simulates, scores and writes the run folder's files (the folder is claimed by the caller).
void runAndWrite(const RunOptions& o, const ResolvedRun& in, const fs::path& dir, std::ostream& out,
                 std::ostream& err) {
  std::vector<std::unique_ptr<MethodRunner>> runners;
  const RunRecord record = simulate(o, in, runners);
  throwIfStopped();
  const RunEvaluation evaluation = evaluateRun(record, in.evaluation);
  writeRunOutputs(dir, record, evaluation);
  const std::string static_map_method = writeStaticMap(dir, record, runners);
  nlohmann::json config = runConfigJson(o, in, record.frameCount());
  config["static_map"] = static_map_method.empty() ? nlohmann::json()
                                                   : nlohmann::json{{"file", "static_map.pcd"},
                                                                    {"method", static_map_method}};
  eval::writeFileAtomic(dir / "run_config.json", config.dump(2) + "\n");
  const RunResults results = runResults(record, evaluation);
  if (!o.quiet)
    out << formatResultsTable(in.scenario.name, static_cast<int>(record.frameCount()),
                              results.methods);
  throwIfStopped();
  if (o.report) {
    const ReportOutcome report = writeRunReport(dir, results);
    if (!report.warning.empty()) err << "slammot run: warning: " << report.warning << "\n";
  }
  throwIfStopped();
  if (!o.quiet) out << "run folder: " << dir.string() << "\n";
}

}  // namespace

std::string forcedGapsYaml(int gap_length, int gap_start, int gap_period, int frame_count) {
  const int period = gap_period > 0 ? gap_period : gap_length + 40;
  std::string y = "[";
  for (int s = gap_start; s + gap_length <= frame_count; s += period)
    y += std::string(y.size() > 1 ? ", " : "") +
         "{object_id: -1, start_frame: " + std::to_string(s) +
         ", length_frames: " + std::to_string(gap_length) + "}";
  return y + "]";
}

int runCommand(const RunOptions& o, std::ostream& out, std::ostream& err) {
  ResolvedRun in;
  fs::path dir;
  try {
    in = resolveRun(o);
    dir = o.out_dir;
    if (dir.empty())
      dir = eval::defaultRunDir(fs::current_path(), in.scenario.name, std::time(nullptr));
    checkRunFolder(dir, o.force, "run");  // before minutes of simulation, not after
  } catch (const std::exception& e) {
    err << "slammot run: error: " << e.what() << "\n";
    return 2;
  }
  try {
    RunFolder folder(dir, o.force, "run");
    runAndWrite(o, in, dir, out, err);
    folder.complete();
  } catch (const std::exception& e) {
    err << "slammot run: error: " << e.what() << "\n"
        << "slammot run: " << dir.string() << " is marked incomplete (" << kRunFolderMarker
        << "); the files already there are left as they were\n";
    return failureExitCode(1);
  }
  return 0;
}

}  // namespace slammot::driver
