// Issue 20 item 4: `slammot fidelity --profile pointrcnn` against PointRCNN's KITTI val detections
// (the shared data; skipped without it), on 150 frames of two suite scenarios (cars) and on the
// whole VRU scenarios (pedestrians, cyclists). Every judged row passes (rows whose records come
// from one bootstrap unit on a side are "too few"). The whole suite is in eval/BENCHMARKS.md
// ("Detector fidelity"). The old
// false-positive rate (2.8 a sweep, no phantoms) fails its rows, so the test can fail.

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "driver/fidelity/fidelity_command.hpp"
#include "test_paths.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

/// frames: per scenario, 0 the whole scenario.
nlohmann::json runFidelity(const std::string& name, const std::vector<std::string>& scenarios,
                           const std::string& classes, int frames,
                           const std::vector<std::string>& sets = {}) {
  FidelityOptions o;
  o.kitti_root = test::kittiDir();
  o.profile = "pointrcnn";
  o.scenarios = scenarios;
  o.frames = frames;
  o.classes = classes;
  o.detector_sets = sets;
  o.out_dir = fs::temp_directory_path() / ("slammot-pointrcnn-rows-" + name);
  fs::remove_all(o.out_dir);
  std::ostringstream text, log;
  EXPECT_EQ(fidelityCommand(o, text, log), 0);
  std::ifstream in(o.out_dir / "fidelity.json");
  return nlohmann::json::parse(in);
}

const nlohmann::json& classOf(const nlohmann::json& doc, const std::string& cls) {
  for (const auto& c : doc.at("classes"))
    if (c.at("class") == cls) return c;
  throw std::runtime_error("fidelity.json has no class " + cls);
}

/// The keys of the rows that fail, each with its figures for the message.
std::set<std::string> failingRows(const nlohmann::json& c, std::string* what) {
  std::set<std::string> out;
  for (const auto& r : c.at("rows")) {
    if (r.at("verdict") != "fail") continue;
    out.insert(r.at("key").get<std::string>());
    *what += "\n  " + r.at("label").get<std::string>() + ": real " + r.at("real").dump() +
             ", emulator " + r.at("emulator").dump() + ", tolerance " + r.at("tolerance").dump();
  }
  return out;
}

TEST(PointrcnnFidelity, EveryCarRowPasses) {
  SLAMMOT_REQUIRE_KITTI();
  const nlohmann::json car =
      classOf(runFidelity("car", {"roundabout", "dense-grid"}, "Car", 150), "Car");
  EXPECT_GE(car.at("rows_judged").get<int>(), 30);
  std::string what;
  EXPECT_TRUE(failingRows(car, &what).empty()) << what;
}

TEST(PointrcnnFidelity, EveryCyclistAndPedestrianRowPasses) {
  SLAMMOT_REQUIRE_KITTI();
  // The whole scenarios (1080 frames): 150 frames each hold too few occluded pedestrians and
  // long false-positive chains for the recall-occluded-2 and chain-p99 rows.
  const nlohmann::json doc =
      runFidelity("vru", {"school-crossing", "cyclist-truck-turn", "ped-bus-crossing"},
                  "Pedestrian,Cyclist", 0);
  const nlohmann::json& cyclist = classOf(doc, "Cyclist");
  EXPECT_GE(cyclist.at("rows_judged").get<int>(), 25);
  std::string what;
  EXPECT_TRUE(failingRows(cyclist, &what).empty()) << what;
  const nlohmann::json& pedestrian = classOf(doc, "Pedestrian");
  EXPECT_GE(pedestrian.at("rows_judged").get<int>(), 30);
  what.clear();
  EXPECT_TRUE(failingRows(pedestrian, &what).empty()) << what;
}

TEST(PointrcnnFidelity, TheOldFalsePositiveRateFailsItsRows) {
  SLAMMOT_REQUIRE_KITTI();
  // 2.8 a frame as measured in the camera's view, drawn per 360-degree sweep, no phantoms.
  const nlohmann::json car = classOf(
      runFidelity("old-fp", {"roundabout", "dense-grid"}, "Car", 150,
                  {"detector.fp_rate_per_frame=2.8", "detector.overrides.fp_rate_fov_deg=360",
                   "detector.persistent_false_positives.enabled=false"}),
      "Car");
  std::string what;
  const std::set<std::string> failing = failingRows(car, &what);
  EXPECT_EQ(failing.count("fp_per_frame"), 1u) << what;
}

}  // namespace
}  // namespace slammot::driver
