#pragma once
// Just enough reading of SUMO's own XML (net, routes, polygons) to check a scenario and to build
// its static scene. SUMO writes flat, attribute-only tags, so a tag scanner suffices.

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/lidar/static_world.hpp"

namespace slammot::sim {

struct XmlTag {
  std::string name;
  std::map<std::string, std::string> attrs;
  int line = 0;
};

/// Calls `visit` for every opening tag, in file order. Throws ScenarioError on unreadable files.
void scanXmlTags(const std::filesystem::path& file,
                 const std::function<void(const XmlTag&)>& visit);

struct LaneShape {
  std::vector<Eigen::Vector2d> points_m;
  double width_m = 3.2;
};

struct NetInfo {
  std::set<std::string> edges;                               ///< Non-internal edge ids.
  std::vector<LaneShape> lanes;                              ///< Non-internal lanes.
  Eigen::Vector2d boundary_min_m = Eigen::Vector2d::Zero();  ///< location convBoundary.
  Eigen::Vector2d boundary_max_m = Eigen::Vector2d::Zero();
};

NetInfo readNet(const std::filesystem::path& net_file);

/// Edge ids a routes file refers to (route edges, trip/flow/walk/personTrip from, to, via), with
/// their lines.
std::vector<std::pair<std::string, int>> routeEdgeRefs(const std::filesystem::path& routes_file);

/// SUMO silently drops vehicles, persons and flows listed out of departure order; throws
/// ScenarioError naming the line of the first one.
void checkDepartureOrder(const std::filesystem::path& routes_file);

/// Buildings from a SUMO polygon file: every <poly> (optionally only those of `type`), height from
/// a child <param key="height"> or `default_height_m`.
std::vector<Building> readPolygonBuildings(const std::filesystem::path& poly_file,
                                           double default_height_m, const std::string& type);

/// Parses "x,y x,y ..." (SUMO shape); z components are ignored.
std::vector<Eigen::Vector2d> parseShape(const std::string& shape, const std::string& context);

}  // namespace slammot::sim
