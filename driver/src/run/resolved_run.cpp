#include "driver/run/resolved_run.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "driver/run/method_names.hpp"
#include "driver/run/sim_frame_source.hpp"
#include "sim/scenario/scenario_file.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

/// The block parsers name keys, not places: an error naming a key that the scenario file holds
/// gets that key's file:line:col in place of "<file> (with overrides)".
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

void checkOptions(const RunOptions& o) {
  if (o.frames < 0) throw std::invalid_argument("--frames must be >= 0");
  if (o.gap_length < 0 || o.gap_start < 0 || o.gap_period < 0)
    throw std::invalid_argument("--gap-length/--gap-start/--gap-period must be >= 0");
}

/// --detector-override, --seed, --gap-length, then every --set, into the blocks' nodes.
void applyOverrides(const RunOptions& o, ResolvedRun& r) {
  for (const auto& ov : o.detector_overrides)
    mergeYamlOverride(r.detector_yaml, ov, "--detector-override");
  if (o.seed) setYamlKey(r.detector_yaml, "seed", std::to_string(*o.seed), "--seed");
  if (o.gap_length > 0) {
    const int frames = o.frames > 0 ? o.frames : scenarioFrameCount(r.scenario);
    setYamlKey(r.detector_yaml, "forced_gaps",
               forcedGapsYaml(o.gap_length, o.gap_start, o.gap_period, frames), "--gap-length");
  }
  for (const auto& text : o.sets) {
    const SetOverride s = parseSetOverride(text);
    YamlBlock& block = isCoreBlock(s.block)    ? coreBlock(r.core, s.block)
                       : s.block == "detector" ? r.detector_yaml
                                               : r.evaluation_yaml;
    setYamlKey(block, s.path, s.value, "--set " + text);
  }
}

ResolvedRun resolveLoaded(const sim::ScenarioFile& file, const std::vector<PipelineMethod>& methods,
                          const RunOptions& o) {
  ResolvedRun r;
  r.scenario = file.scenario;
  if (o.seed) r.scenario.seed = *o.seed;
  r.detector_yaml = fileBlock(file.yaml, "detector");
  r.evaluation_yaml = fileBlock(file.yaml, "evaluation");
  r.core = {o.tracker_defaults ? YamlBlock{} : fileBlock(file.yaml, "tracker"),
            fileBlock(file.yaml, "odometry"), fileBlock(file.yaml, "joint")};
  applyOverrides(o, r);
  const std::string where = r.scenario.file.string() + " (with overrides)";
  try {
    r.detector = sim::detectorConfigFromNode(r.detector_yaml.node, where);
    r.evaluation = evalSettingsFromNode(r.evaluation_yaml.node, where);
    r.methods = resolveMethods(methods, r.core, where, !o.keep_dynamic_points);
  } catch (const std::exception& e) {
    throw std::invalid_argument(withKeyLocation(r.scenario.file, e.what()));
  }
  return r;
}

}  // namespace

ResolvedRun resolveRun(const RunOptions& o) {
  const std::vector<PipelineMethod> methods = parseMethodSelection(o.methods);
  checkOptions(o);
  return resolveLoaded(sim::loadScenarioFile(o.scenario), methods, o);
}

ResolvedRun resolveRun(const sim::ScenarioFile& file, const RunOptions& o) {
  const std::vector<PipelineMethod> methods = parseMethodSelection(o.methods);
  checkOptions(o);
  return resolveLoaded(file, methods, o);
}

}  // namespace slammot::driver
