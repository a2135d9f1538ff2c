// Scenario loading: the committed scenarios load; bad input fails naming the file and the key.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_file.hpp"
#include "test_paths.hpp"

namespace slammot::sim {
namespace {

namespace fs = std::filesystem;

/// Writes a scenario.yaml into a fresh temp folder; SUMO files point at the smoke scenario's.
fs::path writeScenario(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / ("slammot_scenario_test_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << body;
  return dir / "scenario.yaml";
}

std::string smokeFile(const std::string& f) {
  return (slammot::test::sourceDir() / "scenarios" / "smoke" / f).string();
}

std::string base(const std::string& extra = "", const std::string& routes = "") {
  return "sumo:\n  net: " + smokeFile("smoke.net.xml") +
         "\n  routes: " + (routes.empty() ? smokeFile("smoke.rou.xml") : routes) +
         "\nego: ego\nduration_s: 5\nseed: 3\n" + extra;
}

void expectError(const fs::path& file, const std::string& key) {
  try {
    loadScenario(file);
    FAIL() << "expected ScenarioError for " << key;
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
  }
}

TEST(Scenario, SmokeLoadsByName) {
  const Scenario s = loadScenario("smoke");
  EXPECT_EQ(s.name, "smoke");
  EXPECT_EQ(s.ego_id, "ego");
  EXPECT_DOUBLE_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.sensor.rings(), 64);
  EXPECT_TRUE(fs::exists(s.sumo.net_file));
  EXPECT_EQ(s.parked.size(), 1u);
  EXPECT_EQ(s.world.buildings.size(), 5u);
  // One obstacle listed, the rest street poles along both sides of the 400 m road.
  EXPECT_GT(s.world.obstacles.size(), 30u);
  EXPECT_TRUE(s.street_furniture.enabled);
  const YAML::Node yaml = loadScenarioFile("smoke").yaml;
  EXPECT_EQ(yaml["detector"]["profile"].as<std::string>(), "pvrcnn");
  EXPECT_TRUE(yaml["evaluation"]["iou_threshold"]);
}

TEST(Scenario, StreetPolesStandBesideTheRoadNeverOnIt) {
  const Scenario s = loadScenario("smoke");
  // smoke: two 2-lane edges along y = 0 (lanes 3.2 m wide), so the road spans |y| <= 6.4 m.
  int poles = 0;
  for (const Box3& b : s.world.obstacles) {
    if (b.height_m != s.street_furniture.pole_height_m) continue;
    ++poles;
    EXPECT_GE(std::abs(b.center_m.y()), 6.4 + s.street_furniture.curb_offset_m - 0.1)
        << b.center_m.transpose();
    EXPECT_DOUBLE_EQ(b.center_m.z(), 0.5 * s.street_furniture.pole_height_m);
  }
  EXPECT_GT(poles, 30);
  // Deterministic from the seed.
  const Scenario again = loadScenario("smoke");
  ASSERT_EQ(again.world.obstacles.size(), s.world.obstacles.size());
  for (std::size_t i = 0; i < s.world.obstacles.size(); ++i)
    EXPECT_EQ(again.world.obstacles[i].center_m, s.world.obstacles[i].center_m);
}

TEST(Scenario, IntersectionLoadsWithBlockBuildings) {
  const Scenario s = loadScenario("intersection-occlusion");
  EXPECT_GE(s.world.buildings.size(), 16u);  // blocks split into lots of ~16 m frontage
  EXPECT_FALSE(s.parked.empty());
  for (const Building& b : s.world.buildings) EXPECT_GE(b.height_m, s.block_buildings.min_height_m);
}

TEST(Scenario, UnknownKeysAreNamed) {
  expectError(writeScenario("unknown_top", base("colour: red\n")), "colour");
  expectError(writeScenario("unknown_scene", base("scene:\n  trees: 3\n")), "scene.trees");
  expectError(writeScenario("unknown_sensor", base("sensor: {preset: vlp16, beams: 3}\n")),
              "sensor.beams");
}

TEST(Scenario, MissingFilesAndKeysAreNamed) {
  expectError(writeScenario("missing_net",
                            "sumo:\n  net: nope.net.xml\n  routes: r.xml\nego: e\n"
                            "duration_s: 1\n"),
              "sumo.net");
  expectError(writeScenario("missing_ego", "sumo:\n  net: " + smokeFile("smoke.net.xml") +
                                               "\n  routes: " + smokeFile("smoke.rou.xml") +
                                               "\nduration_s: 1\n"),
              "ego");
  expectError(writeScenario("bad_duration",
                            base("").replace(base("").find("duration_s: 5"), 13, "duration_s: -1")),
              "duration_s");
  EXPECT_THROW(loadScenario("no-such-scenario"), ScenarioError);
}

TEST(Scenario, RouteEdgesMissingFromTheNetAreNamed) {
  const fs::path dir = fs::temp_directory_path() / "slammot_scenario_test_routes";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.rou.xml")
      << "<routes>\n  <route id=\"r\" edges=\"WE nowhere\"/>\n</routes>\n";
  const fs::path file = writeScenario("bad_edge", base("", (dir / "bad.rou.xml").string()));
  try {
    loadScenario(file);
    FAIL();
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("nowhere"), std::string::npos) << msg;
    EXPECT_NE(msg.find("sumo.routes"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad.rou.xml:2"), std::string::npos) << msg;
  }
}

TEST(Scenario, SensorPresetAndInlineTable) {
  const Scenario a = loadScenario(writeScenario("vlp", base("sensor: vlp16\n")));
  EXPECT_EQ(a.sensor.rings(), 16);
  const Scenario b = loadScenario(writeScenario(
      "inline",
      base("sensor:\n  elevation_deg: [2, 0, -2, -4]\n  azimuth_steps: 360\n  max_range_m: 50\n")));
  EXPECT_EQ(b.sensor.rings(), 4);
  EXPECT_EQ(b.sensor.azimuth_steps, 360);
  EXPECT_DOUBLE_EQ(b.sensor.max_range_m, 50.0);
  expectError(writeScenario("ascending", base("sensor:\n  elevation_deg: [-2, 0]\n")),
              "sensor.elevation_deg");
  expectError(writeScenario("rate", base("sensor: {rotation_rate_hz: 20}\n")), "sensor");
}

TEST(Scenario, PassThroughSectionsReachTheDriverAsNodes) {
  const ScenarioFile f = loadScenarioFile(writeScenario(
      "raw", base("detector:\n  profile: pointrcnn\n  recall: 0.9\nexpected:\n  mota_min: 0.5\n"
                  "methods: [conf, ab3dmot]\n")));
  EXPECT_EQ(f.yaml["detector"]["profile"].as<std::string>(), "pointrcnn");
  EXPECT_TRUE(f.yaml["detector"]["recall"]);
  EXPECT_TRUE(f.yaml["expected"]["mota_min"]);
  EXPECT_EQ(f.yaml["methods"][1].as<std::string>(), "ab3dmot");
  EXPECT_FALSE(f.yaml["detector"].Mark().is_null());  // line numbers kept for error messages
  EXPECT_FALSE(f.yaml["evaluation"]);
}

}  // namespace
}  // namespace slammot::sim
