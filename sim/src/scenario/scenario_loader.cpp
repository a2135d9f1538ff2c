#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "../lidar/lidar_yaml.hpp"
#include "scenario_world.hpp"
#include "scenario_yaml.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_file.hpp"
#include "sim/scenario/text_file.hpp"
#include "sumo_xml.hpp"
#include "yaml_keys.hpp"

namespace slammot::sim {
namespace {

namespace fs = std::filesystem;
using namespace scenario_yaml;

}  // namespace

fs::path scenariosDir() {
  if (const char* env = std::getenv("SLAMMOT_SCENARIOS_DIR")) return env;
  return fs::path(SLAMMOT_SOURCE_DIR) / "scenarios";
}

fs::path resolveScenarioPath(const fs::path& name_or_path) {
  const std::string s = name_or_path.string();
  if (s.find('/') != std::string::npos || name_or_path.extension() == ".yaml") return name_or_path;
  return scenariosDir() / name_or_path / "scenario.yaml";
}

namespace {

SumoSettings readSumo(const YAML::Node& sumo, const Ctx& sc, const fs::path& dir) {
  if (!sumo) sc.fail("missing");
  checkKeys(sumo, sc,
            {"net", "routes", "additional", "lanechange_duration_s", "lateral_resolution_m",
             "context_margin_m"});
  SumoSettings out;
  out.net_file = existingFile(dir, get<std::string>(sumo, "net", sc), sc / "net");
  out.routes_file = existingFile(dir, get<std::string>(sumo, "routes", sc), sc / "routes");
  for (const auto& a : getOr<std::vector<std::string>>(sumo, "additional", sc, {}))
    out.additional_files.push_back(existingFile(dir, a, sc / "additional"));
  out.lanechange_duration_s = getOr(sumo, "lanechange_duration_s", sc, out.lanechange_duration_s);
  out.lateral_resolution_m = getOr(sumo, "lateral_resolution_m", sc, out.lateral_resolution_m);
  out.context_margin_m = getOr(sumo, "context_margin_m", sc, out.context_margin_m);
  if (!(out.lanechange_duration_s > 0.0) && !(out.lateral_resolution_m > 0.0))
    (sc / "lanechange_duration_s").fail("instant lane changes make ground truth jump; set > 0");
  return out;
}

ScenarioFile loadScenarioUnguarded(const fs::path& name_or_path) {
  const fs::path file = resolveScenarioPath(name_or_path);
  if (!fs::is_regular_file(file))
    throw ScenarioError(file.string() + ": scenario file not found (from '" +
                        name_or_path.string() + "')");
  requireTextFile(file, "a scenario YAML file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {  // "file:line:col: msg", not yaml-cpp's "error at line"
    throw ScenarioError(e.mark.is_null()
                            ? file.string() + ": " + e.what()
                            : file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                                  std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  yaml_keys::rejectDuplicateKeys(root, file.string());
  const Ctx ctx{file.string(), ""};
  checkKeys(root, ctx,
            {"name", "description", "sumo", "ego", "duration_s", "seed", "sensor", "scene",
             "detector", "evaluation", "expected", "methods", "tracker", "odometry", "joint"});
  const fs::path dir = file.parent_path();
  Scenario s;
  s.file = file;
  s.name = getOr<std::string>(root, "name", ctx, dir.filename().string());
  s.description = getOr<std::string>(root, "description", ctx, "");
  s.ego_id = get<std::string>(root, "ego", ctx);
  s.duration_s = get<double>(root, "duration_s", ctx);
  if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s))
    (ctx / "duration_s").fail("must be > 0");
  s.seed = getOr<std::uint64_t>(root, "seed", ctx, 1);

  s.sumo = readSumo(root["sumo"], ctx / "sumo", dir);
  const NetInfo net = readNet(s.sumo.net_file);
  for (const auto& [edge, line] : routeEdgeRefs(s.sumo.routes_file))
    if (!net.edges.count(edge))
      throw ScenarioError(s.sumo.routes_file.string() + ":" + std::to_string(line) +
                          ": sumo.routes: edge '" + edge + "' is not in " +
                          s.sumo.net_file.string());

  checkDepartureOrder(s.sumo.routes_file);

  try {
    s.sensor = root["sensor"] ? parseLidarNode(root["sensor"], file.string() + ": sensor")
                              : hdl64eConfig();
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    throw ScenarioError(msg.find(file.string()) == 0 ? msg : file.string() + ": sensor: " + msg);
  }
  if (std::abs(s.sensor.sweepPeriod_s() - 0.1) > 1e-9)
    (ctx / "sensor").fail("rotation_rate_hz must be 10 (one sweep per 0.1 s SUMO step)");

  s.world.ground_min_m =
      net.boundary_min_m - Eigen::Vector2d::Constant(s.sensor.max_range_m + 30.0);
  s.world.ground_max_m =
      net.boundary_max_m + Eigen::Vector2d::Constant(s.sensor.max_range_m + 30.0);
  if (root["scene"]) readScene(root["scene"], ctx / "scene", dir, net, s);

  return {std::move(s), root};
}

}  // namespace

Scenario loadScenario(const fs::path& name_or_path) {
  return loadScenarioFile(name_or_path).scenario;
}

ScenarioFile loadScenarioFile(const fs::path& name_or_path) {
  try {
    return loadScenarioUnguarded(name_or_path);
  } catch (const YAML::Exception& e) {  // a conversion the checks above did not foresee (fuzzing)
    const std::string file = resolveScenarioPath(name_or_path).string();
    throw ScenarioError(e.mark.is_null() ? file + ": " + e.msg
                                         : file + ":" + std::to_string(e.mark.line + 1) + ":" +
                                               std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

}  // namespace slammot::sim
