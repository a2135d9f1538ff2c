// SimulatedRun on the smoke scenario: SUMO + Embree end to end, against SUMO's own numbers.

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include "sim/simulation.hpp"
#include "slammot/core/se3.hpp"

namespace slammot::sim {
namespace {

TEST(SimulatedRun, SmokeRunHasEgoBoxesBehindTheBumperAndNoJumps) {
  const Scenario scenario = loadScenario("smoke");
  SimulatedRun run(scenario);
  EXPECT_EQ(run.frameCount(), 100);
  SimFrame f;
  std::map<std::string, Eigen::Vector3d> fronts;  // SUMO front bumpers at the next sweep start
  std::map<int, std::pair<Eigen::Vector3d, double>> last;  // id -> centre, speed
  int frames = 0, checked_fronts = 0;
  Eigen::Vector3d last_ego = Eigen::Vector3d::Zero();
  while (run.next(f)) {
    ASSERT_EQ(f.frame.index, frames);
    ASSERT_TRUE(f.frame.points.consistent());
    ASSERT_EQ(f.gt.point_hit_id.size(), f.frame.points.size());
    EXPECT_GT(f.frame.points.size(), 60000u);
    EXPECT_TRUE(f.frame.detections.empty());
    const Eigen::Vector3d ego = f.gt.T_world_ego.translation();
    if (frames > 0) {
      EXPECT_LT((ego - last_ego).norm(), 11.0 * 0.1 + 0.05);  // ego maxSpeed 11
    }
    last_ego = ego;
    for (const GroundTruthObject& o : f.gt.objects) {
      EXPECT_NE(o.name, "ego");
      auto fr = fronts.find(o.name);
      if (fr != fronts.end()) {  // centre = front - (L/2) heading, z = ground + H/2
        const Eigen::Vector3d expect = fr->second -
                                       0.5 * o.box_world.length_m * o.box_world.heading() +
                                       Eigen::Vector3d(0, 0, 0.5 * o.box_world.height_m);
        EXPECT_LT((o.box_world.center_m - expect).norm(), 1e-6) << o.name;
        ++checked_fronts;
      }
      auto it = last.find(o.id);
      if (it != last.end()) {
        const double max_step = std::max(it->second.second, o.speed_mps) * 0.1 + 0.05;
        EXPECT_LT((o.box_world.center_m - it->second.first).norm(), max_step) << o.name;
      }
      last[o.id] = {o.box_world.center_m, o.speed_mps};
      EXPECT_EQ(o.points_on_object,
                std::count(f.gt.point_hit_id.begin(), f.gt.point_hit_id.end(), o.id));
      EXPECT_GE(o.visible_fraction, 0.0);
      EXPECT_LE(o.visible_fraction, 1.0);
    }
    fronts.clear();
    for (const std::string& id : libsumo::Vehicle::getIDList()) {
      const auto p = libsumo::Vehicle::getPosition3D(id);
      fronts[id] = {p.x, p.y, p.z};
    }
    ++frames;
  }
  EXPECT_EQ(frames, 100);
  EXPECT_GT(checked_fronts, 300);
}

TEST(SimulatedRun, SmokeSeesTheTruckAndItHidesTheLeadCar) {
  SimulatedRun run(loadScenario("smoke"));
  SimFrame f;
  int truck_points = 0, lead_hidden_frames = 0, parked_seen = 0;
  while (run.next(f)) {
    for (const GroundTruthObject& o : f.gt.objects) {
      if (o.name == "truck") truck_points += o.points_on_object;
      if (o.name == "lead" && o.visible_fraction < 0.5) ++lead_hidden_frames;
      if (o.name == "parked_van" && o.points_on_object > 0) {
        EXPECT_TRUE(o.parked);
        EXPECT_EQ(o.cls, ObjectClass::kVan);
        ++parked_seen;
      }
    }
  }
  EXPECT_GT(truck_points, 100 * 200);
  EXPECT_GT(lead_hidden_frames, 50);
  EXPECT_GT(parked_seen, 10);
}

TEST(SimulatedRun, SameSeedTwiceIsBitIdentical) {
  const Scenario scenario = loadScenario("smoke");
  std::vector<SimFrame> first;
  {
    SimulatedRun run(scenario);
    SimFrame f;
    for (int i = 0; i < 15 && run.next(f); ++i) first.push_back(f);
  }
  SimulatedRun run(scenario);
  SimFrame f;
  for (const SimFrame& a : first) {
    ASSERT_TRUE(run.next(f));
    ASSERT_EQ(a.frame.points.size(), f.frame.points.size());
    for (std::size_t i = 0; i < a.frame.points.size(); ++i) {
      ASSERT_EQ(a.frame.points.xyz_m[i], f.frame.points.xyz_m[i]);
      ASSERT_EQ(a.frame.points.intensity[i], f.frame.points.intensity[i]);
    }
    EXPECT_EQ(a.gt.point_hit_id, f.gt.point_hit_id);
    ASSERT_EQ(a.gt.objects.size(), f.gt.objects.size());
    EXPECT_TRUE(a.gt.T_world_ego.isApprox(f.gt.T_world_ego, 0.0));
    for (std::size_t i = 0; i < a.gt.objects.size(); ++i) {
      EXPECT_EQ(a.gt.objects[i].id, f.gt.objects[i].id);
      EXPECT_EQ(a.gt.objects[i].box_world.center_m, f.gt.objects[i].box_world.center_m);
      EXPECT_EQ(a.gt.objects[i].visible_fraction, f.gt.objects[i].visible_fraction);
    }
  }
}

TEST(SimulatedRun, OnlyOneRunPerProcess) {
  const Scenario scenario = loadScenario("smoke");
  SimulatedRun run(scenario);
  EXPECT_THROW(SimulatedRun second(scenario), std::logic_error);
}

TEST(SimulatedRun, EgoThatNeverDepartsIsAClearError) {
  Scenario scenario = loadScenario("smoke");
  scenario.ego_id = "ghost";
  try {
    SimulatedRun run(scenario);
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("ego"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenario.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slammot::sim
