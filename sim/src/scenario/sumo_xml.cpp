#include "sumo_xml.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/scenario/scenario.hpp"

namespace slammot::sim {

void scanXmlTags(const std::filesystem::path& file,
                 const std::function<void(const XmlTag&)>& visit) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string() + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t pos = 0;
  int line = 1;
  std::size_t counted = 0;
  auto lineAt = [&](std::size_t p) {
    for (; counted < p; ++counted)
      if (text[counted] == '\n') ++line;
    return line;
  };
  while ((pos = text.find('<', pos)) != std::string::npos) {
    if (text.compare(pos, 4, "<!--") == 0) {
      pos = text.find("-->", pos);
      if (pos == std::string::npos) break;
      continue;
    }
    if (pos + 1 < text.size() &&
        (text[pos + 1] == '?' || text[pos + 1] == '/' || text[pos + 1] == '!')) {
      pos = text.find('>', pos);
      if (pos == std::string::npos) break;
      continue;
    }
    XmlTag tag;
    tag.line = lineAt(pos);
    std::size_t p = pos + 1;
    while (p < text.size() && !std::isspace(static_cast<unsigned char>(text[p])) &&
           text[p] != '>' && text[p] != '/')
      tag.name.push_back(text[p++]);
    for (;;) {
      while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
      if (p >= text.size() || text[p] == '>' || text[p] == '/') break;
      const std::size_t eq = text.find('=', p);
      if (eq == std::string::npos)
        throw ScenarioError(file.string() + ":" + std::to_string(tag.line) + ": malformed tag");
      std::string key = text.substr(p, eq - p);
      while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
      std::size_t q = eq + 1;
      while (q < text.size() && std::isspace(static_cast<unsigned char>(text[q]))) ++q;
      if (q >= text.size() || (text[q] != '"' && text[q] != '\''))
        throw ScenarioError(file.string() + ":" + std::to_string(tag.line) +
                            ": unquoted attribute " + key);
      const std::size_t end = text.find(text[q], q + 1);
      if (end == std::string::npos)
        throw ScenarioError(file.string() + ":" + std::to_string(tag.line) +
                            ": unterminated attribute " + key);
      tag.attrs[key] = text.substr(q + 1, end - q - 1);
      p = end + 1;
    }
    visit(tag);
    pos = p;
  }
}

std::vector<Eigen::Vector2d> parseShape(const std::string& shape, const std::string& context) {
  std::vector<Eigen::Vector2d> pts;
  std::istringstream in(shape);
  std::string tok;
  while (in >> tok) {
    double x = 0, y = 0;
    char comma = 0;
    std::istringstream t(tok);
    if (!(t >> x >> comma >> y) || comma != ',')
      throw ScenarioError(context + ": bad shape point '" + tok + "'");
    pts.emplace_back(x, y);
  }
  return pts;
}

NetInfo readNet(const std::filesystem::path& net_file) {
  NetInfo net;
  bool in_internal_edge = false;
  scanXmlTags(net_file, [&](const XmlTag& tag) {
    const std::string where = net_file.string() + ":" + std::to_string(tag.line);
    if (tag.name == "location") {
      auto it = tag.attrs.find("convBoundary");
      if (it != tag.attrs.end()) {
        std::string b = it->second;
        for (char& ch : b)
          if (ch == ',') ch = ' ';
        std::istringstream in(b);
        in >> net.boundary_min_m.x() >> net.boundary_min_m.y() >> net.boundary_max_m.x() >>
            net.boundary_max_m.y();
      }
    } else if (tag.name == "edge") {
      const auto fn = tag.attrs.find("function");
      const std::string id = tag.attrs.count("id") ? tag.attrs.at("id") : "";
      in_internal_edge =
          (fn != tag.attrs.end() && fn->second == "internal") || (!id.empty() && id[0] == ':');
      if (!in_internal_edge) net.edges.insert(id);
    } else if (tag.name == "lane" && !in_internal_edge) {
      LaneShape lane;
      if (tag.attrs.count("shape")) lane.points_m = parseShape(tag.attrs.at("shape"), where);
      if (tag.attrs.count("width")) lane.width_m = std::stod(tag.attrs.at("width"));
      if (lane.points_m.size() >= 2) net.lanes.push_back(std::move(lane));
    } else if (tag.name == "junction" || tag.name == "connection" || tag.name == "tlLogic") {
      in_internal_edge = true;  // lanes only follow edges
    }
  });
  if (net.edges.empty()) throw ScenarioError(net_file.string() + ": no edges (not a SUMO net?)");
  return net;
}

std::vector<std::pair<std::string, int>> routeEdgeRefs(const std::filesystem::path& routes_file) {
  std::vector<std::pair<std::string, int>> refs;
  scanXmlTags(routes_file, [&](const XmlTag& tag) {
    for (const char* key : {"edges", "from", "to", "via"}) {
      auto it = tag.attrs.find(key);
      if (it == tag.attrs.end()) continue;
      if (tag.name != "route" && tag.name != "trip" && tag.name != "flow" &&
          tag.name != "vehicle" && tag.name != "walk" && tag.name != "personTrip")
        continue;
      std::istringstream in(it->second);
      std::string edge;
      while (in >> edge) refs.emplace_back(edge, tag.line);
    }
  });
  return refs;
}

void checkDepartureOrder(const std::filesystem::path& routes_file) {
  double last = -1e300;
  std::string last_id;
  scanXmlTags(routes_file, [&](const XmlTag& tag) {
    // Persons share the vehicles' one sorted departure stream.
    const bool flow = tag.name == "flow" || tag.name == "personFlow";
    const char* key = flow ? "begin" : "depart";
    if (tag.name != "vehicle" && tag.name != "trip" && !flow && tag.name != "person") return;
    auto it = tag.attrs.find(key);
    if (it == tag.attrs.end()) return;
    char* end = nullptr;
    const double t = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str()) return;  // "now", "triggered", ...
    const std::string id = tag.attrs.count("id") ? tag.attrs.at("id") : "?";
    if (t < last)
      throw ScenarioError(routes_file.string() + ":" + std::to_string(tag.line) +
                          ": sumo.routes: '" + id + "' departs at " + it->second + " after '" +
                          last_id + "'; SUMO would drop it (sort by departure time)");
    last = t;
    last_id = id;
  });
}

std::vector<Building> readPolygonBuildings(const std::filesystem::path& poly_file,
                                           double default_height_m, const std::string& type) {
  std::vector<Building> out;
  bool last_taken = false;
  scanXmlTags(poly_file, [&](const XmlTag& tag) {
    const std::string where = poly_file.string() + ":" + std::to_string(tag.line);
    if (tag.name == "poly") {
      last_taken = false;
      if (!type.empty() && (!tag.attrs.count("type") || tag.attrs.at("type") != type)) return;
      if (!tag.attrs.count("shape")) throw ScenarioError(where + ": poly without shape");
      Building b;
      b.footprint_m = parseShape(tag.attrs.at("shape"), where);
      if (b.footprint_m.size() > 1 && b.footprint_m.front().isApprox(b.footprint_m.back()))
        b.footprint_m.pop_back();
      if (b.footprint_m.size() < 3) throw ScenarioError(where + ": poly with fewer than 3 points");
      b.height_m = default_height_m;
      out.push_back(std::move(b));
      last_taken = true;
    } else if (tag.name == "param" && last_taken && tag.attrs.count("key") &&
               tag.attrs.at("key") == "height" && tag.attrs.count("value")) {
      out.back().height_m = std::stod(tag.attrs.at("value"));
    }
  });
  return out;
}

}  // namespace slammot::sim
