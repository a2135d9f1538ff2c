#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "../lidar/lidar_yaml.hpp"
#include "block_buildings.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_file.hpp"
#include "sim/scenario/text_file.hpp"
#include "street_furniture.hpp"
#include "sumo_xml.hpp"
#include "yaml_keys.hpp"

namespace slammot::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Reading context: the file and the dotted key path, for error messages.
struct Ctx {
  std::string file;
  std::string key;
  Ctx operator/(const std::string& k) const { return {file, key.empty() ? k : key + "." + k}; }
  Ctx at(std::size_t i) const { return {file, key + "[" + std::to_string(i) + "]"}; }
  [[noreturn]] void fail(const std::string& why) const {
    throw ScenarioError(file + ": " + key + ": " + why);
  }
  /// As fail, with the line and column of `node` (editors jump there).
  [[noreturn]] void failAt(const YAML::Node& node, const std::string& why) const {
    throw ScenarioError(yaml_keys::where(file, node) + ": " + key + ": " + why);
  }
};

void checkKeys(const YAML::Node& node, const Ctx& ctx, const std::set<std::string>& allowed) {
  if (!node.IsMap()) ctx.fail("expected a map");
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) ctx.failAt(kv.first, "a key must be a plain name, not a list or map");
    const auto k = kv.first.as<std::string>();
    if (!allowed.count(k)) (ctx / k).failAt(kv.first, "unknown key");
  }
}

template <typename T>
T get(const YAML::Node& node, const std::string& key, const Ctx& ctx) {
  if (!node[key]) (ctx / key).fail("missing");
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception& e) {
    (ctx / key).failAt(node[key], "bad value (" + e.msg + ")");
  }
}

template <typename T>
T getOr(const YAML::Node& node, const std::string& key, const Ctx& ctx, T fallback) {
  return node[key] ? get<T>(node, key, ctx) : fallback;
}

fs::path existingFile(const fs::path& dir, const std::string& rel, const Ctx& ctx) {
  const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : dir / rel;
  if (!fs::is_regular_file(p)) ctx.fail("file not found: " + p.string());
  requireTextFile(p, ctx.file + ": " + ctx.key + " (SUMO XML)");
  return p;
}

Eigen::Vector2d vec2(const YAML::Node& node, const std::string& key, const Ctx& ctx) {
  const auto v = get<std::vector<double>>(node, key, ctx);
  if (v.size() != 2) (ctx / key).fail("expected [x, y]");
  return {v[0], v[1]};
}

/// A placed box: position [x, y] (bottom centre), size [l, w, h], yaw_deg (ENU, CCW from east),
/// z_m (base height, default ground).
Box3 placedBox(const YAML::Node& node, const Ctx& ctx, double ground_z,
               std::set<std::string> keys) {
  keys.insert({"position", "size", "yaw_deg", "z_m"});
  checkKeys(node, ctx, keys);
  const Eigen::Vector2d xy = vec2(node, "position", ctx);
  const auto size = get<std::vector<double>>(node, "size", ctx);
  if (size.size() != 3 || !(size[0] > 0 && size[1] > 0 && size[2] > 0))
    (ctx / "size").fail("expected [l, w, h], all > 0");
  Box3 b;
  b.length_m = size[0];
  b.width_m = size[1];
  b.height_m = size[2];
  b.yaw_rad = getOr<double>(node, "yaw_deg", ctx, 0.0) * kDeg;
  b.center_m = {xy.x(), xy.y(), getOr<double>(node, "z_m", ctx, ground_z) + 0.5 * size[2]};
  return b;
}

void readBuildings(const YAML::Node& node, const Ctx& ctx, const fs::path& dir, const NetInfo& net,
                   Scenario& s) {
  checkKeys(node, ctx, {"polygons", "from_blocks", "list"});
  if (const auto poly = node["polygons"]) {
    const Ctx pc = ctx / "polygons";
    std::string file, type;
    double height = 12.0;
    if (poly.IsScalar()) {
      file = poly.as<std::string>();
    } else {
      checkKeys(poly, pc, {"file", "type", "height_m"});
      file = get<std::string>(poly, "file", pc);
      type = getOr<std::string>(poly, "type", pc, "");
      height = getOr<double>(poly, "height_m", pc, height);
    }
    const auto found = readPolygonBuildings(existingFile(dir, file, pc), height, type);
    s.world.buildings.insert(s.world.buildings.end(), found.begin(), found.end());
  }
  if (const auto blocks = node["from_blocks"]) {
    const Ctx bc = ctx / "from_blocks";
    BlockBuildings& p = s.block_buildings;
    p.enabled = true;
    if (!blocks.IsScalar() || blocks.as<std::string>() != "true") {
      checkKeys(blocks, bc,
                {"setback_m", "min_height_m", "max_height_m", "cell_m", "min_area_m2",
                 "lot_length_m", "lot_max_inset_m"});
      p.lot_length_m = getOr(blocks, "lot_length_m", bc, p.lot_length_m);
      p.lot_max_inset_m = getOr(blocks, "lot_max_inset_m", bc, p.lot_max_inset_m);
      p.setback_m = getOr(blocks, "setback_m", bc, p.setback_m);
      p.min_height_m = getOr(blocks, "min_height_m", bc, p.min_height_m);
      p.max_height_m = getOr(blocks, "max_height_m", bc, p.max_height_m);
      p.cell_m = getOr(blocks, "cell_m", bc, p.cell_m);
      p.min_area_m2 = getOr(blocks, "min_area_m2", bc, p.min_area_m2);
    }
    if (!(p.cell_m > 0.1) || !(p.min_height_m > 0) || p.max_height_m < p.min_height_m)
      bc.fail("need cell_m > 0.1 and 0 < min_height_m <= max_height_m");
    if (!(p.lot_length_m >= 0) || !(p.lot_max_inset_m >= 0.3))
      bc.fail("need lot_length_m >= 0 and lot_max_inset_m >= 0.3");
    const auto found = blockBuildings(net, p, s.seed);
    s.world.buildings.insert(s.world.buildings.end(), found.begin(), found.end());
  }
  if (const auto list = node["list"]) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Ctx ic = (ctx / "list").at(i);
      checkKeys(list[i], ic, {"footprint", "height_m", "z_m"});
      Building b;
      for (const auto& p : get<std::vector<std::vector<double>>>(list[i], "footprint", ic)) {
        if (p.size() != 2) (ic / "footprint").fail("expected [[x, y], ...]");
        b.footprint_m.emplace_back(p[0], p[1]);
      }
      if (b.footprint_m.size() < 3) (ic / "footprint").fail("needs at least 3 points");
      b.height_m = get<double>(list[i], "height_m", ic);
      b.base_z_m = getOr<double>(list[i], "z_m", ic, s.world.ground_z_m);
      s.world.buildings.push_back(std::move(b));
    }
  }
}

void readScene(const YAML::Node& node, const Ctx& ctx, const fs::path& dir, const NetInfo& net,
               Scenario& s) {
  checkKeys(
      node, ctx,
      {"ground_margin_m", "ground_z_m", "buildings", "obstacles", "parked", "street_furniture"});
  const double margin = getOr<double>(node, "ground_margin_m", ctx, s.sensor.max_range_m + 30.0);
  s.world.ground_z_m = getOr<double>(node, "ground_z_m", ctx, 0.0);
  s.world.ground_min_m = net.boundary_min_m - Eigen::Vector2d::Constant(margin);
  s.world.ground_max_m = net.boundary_max_m + Eigen::Vector2d::Constant(margin);
  if (node["buildings"]) readBuildings(node["buildings"], ctx / "buildings", dir, net, s);
  if (const auto obs = node["obstacles"]) {
    for (std::size_t i = 0; i < obs.size(); ++i)
      s.world.obstacles.push_back(
          placedBox(obs[i], (ctx / "obstacles").at(i), s.world.ground_z_m, {}));
  }
  if (const auto sf = node["street_furniture"]) {
    const Ctx fc = ctx / "street_furniture";
    StreetFurniture& f = s.street_furniture;
    f.enabled = true;
    if (!sf.IsScalar() || sf.as<std::string>() != "true") {
      checkKeys(
          sf, fc,
          {"pole_spacing_m", "spacing_jitter_m", "curb_offset_m", "pole_width_m", "pole_height_m"});
      f.pole_spacing_m = getOr(sf, "pole_spacing_m", fc, f.pole_spacing_m);
      f.spacing_jitter_m = getOr(sf, "spacing_jitter_m", fc, f.spacing_jitter_m);
      f.curb_offset_m = getOr(sf, "curb_offset_m", fc, f.curb_offset_m);
      f.pole_width_m = getOr(sf, "pole_width_m", fc, f.pole_width_m);
      f.pole_height_m = getOr(sf, "pole_height_m", fc, f.pole_height_m);
    }
    if (!(f.pole_spacing_m >= 2.0) || !(f.spacing_jitter_m >= 0) || !(f.curb_offset_m > 0) ||
        !(f.pole_width_m > 0) || !(f.pole_height_m > 0))
      fc.fail("need pole_spacing_m >= 2, spacing_jitter_m >= 0 and positive offsets and sizes");
    const auto poles = streetPoles(net, f, s.world.ground_z_m, s.seed);
    s.world.obstacles.insert(s.world.obstacles.end(), poles.begin(), poles.end());
  }
  if (const auto parked = node["parked"]) {
    for (std::size_t i = 0; i < parked.size(); ++i) {
      const Ctx pc = (ctx / "parked").at(i);
      ParkedVehicle v;
      v.box_world = placedBox(parked[i], pc, s.world.ground_z_m, {"name", "class"});
      v.name = getOr<std::string>(parked[i], "name", pc, "parked_" + std::to_string(i));
      const auto cls = parseObjectClass(getOr<std::string>(parked[i], "class", pc, "car"));
      if (!cls) (pc / "class").fail("unknown class");
      v.cls = *cls;
      s.parked.push_back(std::move(v));
    }
  }
}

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
