#include "driver/run/run_command.hpp"

#include <ctime>
#include <ostream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "driver/map/static_map_pcd.hpp"
#include "driver/report/report.hpp"
#include "driver/run/core_settings.hpp"
#include "driver/run/eval_settings.hpp"
#include "driver/run/method_evaluation.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/progress_bar.hpp"
#include "driver/run/results_table.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/run_loop.hpp"
#include "driver/run/run_outputs.hpp"
#include "driver/run/sim_frame_source.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "driver/version.hpp"
#include "eval/run_paths.hpp"
#include "sim/detector/detector_config.hpp"
#include "sim/scenario/scenario.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

/// The scenario's blocks after every override, checked before anything runs.
struct ResolvedInputs {
  sim::Scenario scenario;
  std::string detector_yaml;
  std::string evaluation_yaml;
  CoreSettingsYaml core;  ///< tracker/odometry/joint blocks, applied on every method's defaults.
  std::string core_where;
  EvalSettings settings;
};

/// The blocks reach their parsers as text, without line numbers: an error naming a key that the
/// scenario file holds gets that key's file:line:col in place of "<file> (with overrides)".
std::string withKeyLocation(const fs::path& file, const std::string& msg) {
  const std::pair<std::string, std::string> markers[] = {{"detector key '", "detector."},
                                                         {"unknown key '", ""}};
  for (const auto& [marker, prefix] : markers) {
    const std::size_t a = msg.find(marker);
    const std::size_t b = a == std::string::npos ? a : msg.find('\'', a + marker.size());
    if (b == std::string::npos) continue;
    const std::string key = prefix + msg.substr(a + marker.size(), b - a - marker.size());
    const std::string loc = sim::yamlKeyLocation(file, key);
    if (loc.empty()) return msg;  // the key came from --set or an override
    const std::string where = file.string() + " (with overrides)";
    return msg.rfind(where, 0) == 0 ? loc + msg.substr(where.size()) : loc + ": " + msg;
  }
  return msg;
}

ResolvedInputs resolveInputs(const RunOptions& o, const std::vector<std::string>& methods) {
  if (o.frames < 0) throw std::invalid_argument("--frames must be >= 0");
  if (o.gap_length < 0 || o.gap_start < 0 || o.gap_period < 0)
    throw std::invalid_argument("--gap-length/--gap-start/--gap-period must be >= 0");
  ResolvedInputs in;
  in.scenario = sim::loadScenario(o.scenario);
  if (o.seed) in.scenario.seed = *o.seed;
  in.detector_yaml = in.scenario.detector_yaml;
  in.evaluation_yaml = in.scenario.evaluation_yaml;
  in.core = {in.scenario.tracker_yaml, in.scenario.odometry_yaml, in.scenario.joint_yaml};
  for (const auto& ov : o.detector_overrides)
    in.detector_yaml = mergeYamlOverride(in.detector_yaml, ov, "--detector-override");
  if (o.seed) in.detector_yaml = setYamlKey(in.detector_yaml, "seed", std::to_string(*o.seed), "--seed");
  if (o.gap_length > 0) {
    const int frames = o.frames > 0 ? o.frames : scenarioFrameCount(in.scenario);
    in.detector_yaml = setYamlKey(in.detector_yaml, "forced_gaps",
                                  forcedGapsYaml(o.gap_length, o.gap_start, o.gap_period, frames),
                                  "--gap-length");
  }
  for (const auto& text : o.sets) {
    const SetOverride s = parseSetOverride(text);
    if (isCoreBlock(s.block)) {
      setCoreKey(in.core, s, "--set " + text);
      continue;
    }
    std::string& block = s.block == "detector" ? in.detector_yaml : in.evaluation_yaml;
    block = setYamlKey(block, s.path, s.value, "--set " + text);
  }
  const std::string where = in.scenario.file.string();
  try {
    sim::detectorConfigFromYaml(in.detector_yaml, where + " (with overrides)");  // validates
    in.settings = evalSettingsFromYaml(in.evaluation_yaml, where + " (with overrides)");
    in.core_where = where + " (with overrides)";
    checkCoreSettings(in.core, methods, in.core_where);
  } catch (const std::exception& e) {
    throw std::invalid_argument(withKeyLocation(in.scenario.file, e.what()));
  }
  return in;
}

nlohmann::json runConfigJson(const RunOptions& o, const ResolvedInputs& in,
                             const std::vector<std::string>& methods, std::size_t frames) {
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
          {"detector_overrides", o.detector_overrides},
          {"sets", o.sets},
          {"gap_length", o.gap_length},
          {"detector_yaml", in.detector_yaml},
          {"evaluation_yaml", in.evaluation_yaml},
          {"tracker_yaml", in.core.tracker_yaml},
          {"odometry_yaml", in.core.odometry_yaml},
          {"joint_yaml", in.core.joint_yaml}};
}

}  // namespace

std::string forcedGapsYaml(int gap_length, int gap_start, int gap_period, int frame_count) {
  const int period = gap_period > 0 ? gap_period : gap_length + 40;
  std::string y = "[";
  for (int s = gap_start; s + gap_length <= frame_count; s += period)
    y += std::string(y.size() > 1 ? ", " : "") + "{object_id: -1, start_frame: " +
         std::to_string(s) + ", length_frames: " + std::to_string(gap_length) + "}";
  return y + "]";
}

int runCommand(const RunOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<std::string> methods;
  ResolvedInputs in;
  fs::path dir;
  try {
    methods = parseMethodSelection(o.methods);
    in = resolveInputs(o, methods);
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
    std::vector<std::unique_ptr<MethodRunner>> runners;
    std::string static_map_method;
    for (const auto& m : methods)
      runners.push_back(
          makeMethodRunner(m, o.ego_from_gt, !o.keep_dynamic_points, in.core, in.core_where));
    auto poses = o.ego_from_gt ? makeGroundTruthPoseStage() : nullptr;
    auto source = makeSimFrameSource(in.scenario, in.detector_yaml);

    ProgressBar bar("run " + in.scenario.name, "frames", !o.quiet);
    RunRecord record = runLockstep(*source, poses.get(), runners, o.frames,
                                   [&bar](int done, int total) { bar.update(done, total); });
    bar.finish();
    if (record.frameCount() == 0) throw std::runtime_error("the simulation produced no frame");
    record.stream.scenario = in.scenario.name;
    record.stream.seed = in.scenario.seed;

    throwIfStopped();
    const RunEvaluation evaluation = evaluateRun(record, in.settings);
    writeRunOutputs(dir, record, evaluation);
    // One static map (every method's odometry builds the same one), moved by the known start into
    // the scenario's world frame like the trajectories.
    for (std::size_t i = 0; i < runners.size(); ++i) {
      std::vector<Eigen::Vector3f> map = runners[i]->staticMap();
      if (map.empty()) continue;
      const Eigen::Isometry3f T = knownStartAlignment(record, record.methods[i]).cast<float>();
      for (Eigen::Vector3f& p : map) p = T * p;
      writeStaticMapPcd(dir / "static_map.pcd", map);
      static_map_method = runners[i]->name();
      break;
    }
    nlohmann::json config = runConfigJson(o, in, methods, record.frameCount());
    config["static_map"] = static_map_method.empty() ? nlohmann::json() : nlohmann::json{
        {"file", "static_map.pcd"}, {"method", static_map_method}};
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
