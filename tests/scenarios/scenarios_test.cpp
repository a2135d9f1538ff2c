// Every committed scenario loads, its ego departs at once, and a few simulated frames carry points
// and ground-truth objects (SUMO + Embree for real; one scenario per test process via ctest).

#include <gtest/gtest.h>

#include "scenario_list.hpp"
#include "sim/scenario/scenario_file.hpp"
#include "sim/simulation.hpp"

namespace slammot::sim {
namespace {

class EveryScenario : public ::testing::TestWithParam<std::string> {};

TEST(ScenarioSuite, HasTheIssueScenarios) {
  const auto names = slammot::test::committedScenarios();
  for (const char* required : {"smoke", "intersection-occlusion", "multilane-trucks",
                               "parked-street", "roundabout", "dense-grid",
                               // VRU occlusion (issue 20)
                               "ped-bus-crossing", "cyclist-truck-turn", "school-crossing"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
}

TEST_P(EveryScenario, LoadsWithItsSections) {
  const ScenarioFile f = loadScenarioFile(GetParam());
  const Scenario& s = f.scenario;
  EXPECT_EQ(s.name, GetParam());
  EXPECT_FALSE(s.description.empty());
  EXPECT_GT(s.duration_s, 0.0);
  EXPECT_EQ(s.sensor.rings(), 64) << "the suite uses the HDL-64E";
  EXPECT_TRUE(f.yaml["detector"]["profile"]);
  EXPECT_TRUE(f.yaml["evaluation"]);
  EXPECT_FALSE(s.world.buildings.empty())
      << "every scenario has buildings (odometry needs structure)";
}

TEST_P(EveryScenario, EgoDepartsAndFirstFramesHavePointsAndObjects) {
  SimulatedRun run(loadScenario(GetParam()));
  SimFrame f;
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(run.next(f)) << "frame " << k;
    if (k == 0) {
      EXPECT_LE(f.gt.stamp_s, 1.0) << "the ego must depart at (or just after) t = 0";
    }
    EXPECT_EQ(f.frame.index, k);
    EXPECT_GT(f.frame.points.size(), 40000u);
    ASSERT_EQ(f.gt.point_hit_id.size(), f.frame.points.size());
    EXPECT_FALSE(f.gt.objects.empty());
    int on_objects = 0;
    for (std::int32_t h : f.gt.point_hit_id) on_objects += h >= 0;
    EXPECT_GT(on_objects, 0) << "frame " << k;
    int with_points = 0;
    for (const GroundTruthObject& o : f.gt.objects) {
      with_points += o.points_on_object > 0;
      EXPECT_NE(o.name, run.scenario().ego_id);
    }
    EXPECT_GE(with_points, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Committed, EveryScenario,
                         ::testing::ValuesIn(slammot::test::committedScenarios()),
                         slammot::test::scenarioParamName);

}  // namespace
}  // namespace slammot::sim
