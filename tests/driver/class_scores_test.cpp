// Per-class scoring (issue 20 item 3): each class entry scores only its own GT objects and
// tracks; the top level stays the all-class figure; a class without GT has no figures.

#include <gtest/gtest.h>

#include <cmath>

#include "driver/run/method_evaluation.hpp"
#include "driver/run/results_json.hpp"
#include "driver/run/results_table.hpp"

namespace slammot::driver {
namespace {

Box3 boxAt(double x, double y, double l, double w, double h) {
  Box3 b;
  b.center_m = {x, y, h / 2};
  b.length_m = l;
  b.width_m = w;
  b.height_m = h;
  return b;
}

/// 10 frames, a car tracked perfectly and a pedestrian never tracked, plus one bicycle false
/// track on frame 0 with no cyclist GT.
RunRecord carTrackedPedestrianMissed() {
  RunRecord run;
  run.stream.scenario = "classes";
  MethodRecord m;
  m.method = "conf";
  for (int f = 0; f < 10; ++f) {
    GroundTruthFrame gt;
    gt.index = f;
    gt.stamp_s = 0.1 * f;
    GroundTruthObject car;
    car.id = 0;
    car.cls = ObjectClass::kVan;  // counts as car
    car.box_world = boxAt(10 + f, 0, 4.5, 1.8, 1.6);
    car.points_on_object = 100;
    GroundTruthObject ped = car;
    ped.id = 1;
    ped.cls = ObjectClass::kPedestrian;
    ped.box_world = boxAt(8, 5, 0.6, 0.5, 1.75);
    gt.objects = {car, ped};
    run.stream.gt.push_back(gt);
    run.stream.detections.emplace_back();
    m.estimate.push_back({gt.stamp_s, gt.T_world_ego});
    TrackOutput t;
    t.id = 7;
    t.cls = ObjectClass::kCar;
    t.box_world = car.box_world;
    m.tracks.push_back({t});
    if (f == 0) {
      TrackOutput bike;
      bike.id = 9;
      bike.cls = ObjectClass::kBicycle;
      bike.box_world = boxAt(20, -5, 1.8, 0.6, 1.7);
      m.tracks.back().push_back(bike);
    }
    m.timings.emplace_back();
  }
  run.methods.push_back(m);
  return run;
}

const MethodScores& classOf(const MethodScores& s, const std::string& name) {
  for (const auto& c : s.classes)
    if (c.name == name) return c.scores;
  throw std::runtime_error("no class " + name);
}

TEST(ClassScores, EachClassScoresOnlyItsObjects) {
  const RunEvaluation e = evaluateRun(carTrackedPedestrianMissed(), EvalSettings{});
  ASSERT_EQ(e.methods.size(), 1u);
  const MethodScores& s = e.methods[0].scores;
  ASSERT_EQ(s.classes.size(), 3u);
  // All classes: 20 GT, 10 FN, 1 FP.
  EXPECT_NEAR(s.mota, 1.0 - 11.0 / 20.0, 1e-12);
  EXPECT_NEAR(classOf(s, "car").mota, 1.0, 1e-12);
  EXPECT_NEAR(classOf(s, "car").recall, 1.0, 1e-12);
  EXPECT_NEAR(classOf(s, "pedestrian").mota, 0.0, 1e-12);
  EXPECT_NEAR(classOf(s, "pedestrian").recall, 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(classOf(s, "cyclist").mota));  // no cyclist GT: no figures
  EXPECT_TRUE(std::isnan(classOf(s, "cyclist").hota));
  EXPECT_TRUE(classOf(s, "car").classes.empty());
}

TEST(ClassScores, JsonCarriesTheTopLevelKeysPerClassAndRoundTrips) {
  const RunEvaluation e = evaluateRun(carTrackedPedestrianMissed(), EvalSettings{});
  const nlohmann::json j = toJson(RunResults{"classes", 1, {e.methods[0].scores}});
  const auto& m = j.at("methods")[0];
  ASSERT_TRUE(m.contains("classes"));
  for (const char* c : {"car", "pedestrian", "cyclist"}) {
    const auto& entry = m.at("classes").at(c);
    for (const auto& [key, value] : m.items()) {
      if (key == "method" || key == "classes") continue;
      EXPECT_TRUE(entry.contains(key)) << c << " lacks " << key;
    }
    EXPECT_FALSE(entry.contains("method"));
  }
  EXPECT_TRUE(m.at("classes").at("cyclist").at("mota").is_null());
  const RunResults back = runResultsFromJson(nlohmann::json::parse(j.dump()), "mem");
  ASSERT_EQ(back.methods[0].classes.size(), 3u);
  EXPECT_NEAR(classOf(back.methods[0], "car").mota, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(classOf(back.methods[0], "cyclist").mota));
}

TEST(ClassScores, TableShowsTheClassesWithGroundTruth) {
  const RunEvaluation e = evaluateRun(carTrackedPedestrianMissed(), EvalSettings{});
  const std::string table = formatResultsTable("classes", 10, {e.methods[0].scores});
  EXPECT_NE(table.find("per class"), std::string::npos);
  EXPECT_NE(table.find("pedestrian"), std::string::npos);
  EXPECT_EQ(table.find("cyclist"), std::string::npos);
}

TEST(ClassScores, MalformedClassesAreNamed) {
  const RunEvaluation e = evaluateRun(carTrackedPedestrianMissed(), EvalSettings{});
  nlohmann::json j = toJson(RunResults{"classes", 1, {e.methods[0].scores}});
  j["methods"][0]["classes"]["pedestrian"].erase("hota");
  try {
    runResultsFromJson(j, "r.json");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& ex) {
    EXPECT_NE(std::string(ex.what()).find("classes.pedestrian"), std::string::npos) << ex.what();
  }
}

}  // namespace
}  // namespace slammot::driver
