// Pedestrians and cyclists (issue 20 item 2): SUMO persons and bicycles of the VRU scenarios reach
// the ground truth with their class and body size, standing on the road, and the ray caster puts
// LiDAR returns on them (one scenario per test process via ctest).

#include <algorithm>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "scenario_list.hpp"
#include "sim/simulation.hpp"

namespace slammot::sim {
namespace {

struct VruCase {
  std::string scenario;
  std::string flow;  ///< SUMO flow id prefix of the bodies whose size is checked
  ObjectClass cls;
  double length_m, width_m, height_m;
};

void PrintTo(const VruCase& c, std::ostream* os) { *os << c.scenario; }  // for ctest's listing

class VruScenario : public ::testing::TestWithParam<VruCase> {};

TEST_P(VruScenario, BodiesInGroundTruthWithPointsOnThem) {
  const VruCase& c = GetParam();
  SimulatedRun run(loadScenario(c.scenario));
  SimFrame f;
  int seen = 0, with_points = 0, frames = 0;
  for (; frames < 60 && run.next(f); ++frames) {
    for (const GroundTruthObject& o : f.gt.objects) {
      if (o.cls != c.cls) continue;
      ++seen;
      with_points += o.points_on_object > 0;
      if (o.name.rfind(c.flow, 0) != 0) continue;
      EXPECT_NEAR(o.box_world.length_m, c.length_m, 1e-9) << o.name;
      EXPECT_NEAR(o.box_world.width_m, c.width_m, 1e-9) << o.name;
      EXPECT_NEAR(o.box_world.height_m, c.height_m, 1e-9) << o.name;
      // Flat net (z = 0): the body stands on the road.
      EXPECT_NEAR(o.box_world.center_m.z() - 0.5 * o.box_world.height_m, 0.0, 1e-6) << o.name;
      EXPECT_FALSE(o.parked);
    }
  }
  ASSERT_EQ(frames, 60);
  EXPECT_GT(seen, 60) << "expected several " << toString(c.cls) << "s per frame";
  EXPECT_GT(with_points, seen / 4) << "the LiDAR should see a good share of them";
}

INSTANTIATE_TEST_SUITE_P(Committed, VruScenario,
                         ::testing::Values(VruCase{"ped-bus-crossing", "behind_bus",
                                                   ObjectClass::kPedestrian, 0.5, 0.6, 1.75},
                                           VruCase{"cyclist-truck-turn", "bike",
                                                   ObjectClass::kCyclist, 1.8, 0.6, 1.7},
                                           VruCase{"school-crossing", "pupils",
                                                   ObjectClass::kPedestrian, 0.35, 0.45, 1.3}),
                         [](const ::testing::TestParamInfo<VruCase>& p) {
                           std::string n = p.param.scenario;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace slammot::sim
