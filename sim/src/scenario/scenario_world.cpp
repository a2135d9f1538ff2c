#include "scenario_world.hpp"

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "block_buildings.hpp"
#include "street_furniture.hpp"

namespace slammot::sim::scenario_yaml {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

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

}  // namespace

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

}  // namespace slammot::sim::scenario_yaml
