// Pedestrians and cyclists (issue 20 item 2): SUMO persons and bicycles of the VRU scenarios reach
// the ground truth with their class, standing on the road, and the ray caster puts LiDAR returns
// on them (one scenario per test process via ctest). A cyclist's box is its type's; a person's is
// the annotator's box about its body (docs/fidelity.md, "Pedestrian boxes"): KITTI's per-track
// size within 2 sd, scaled by the type's height over KITTI's mean, one size per person.

#include <algorithm>
#include <map>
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
  double length_m, width_m, height_m;  ///< the type's body
};

/// A person's label: KITTI's per-track mean +- 2 sd (l 0.820 +- 0.232, w 0.681 +- 0.153, h 1.736
/// +- 0.128 m) times the type's height over 1.736 m.
void expectPersonLabel(const Box3& b, const VruCase& c, const std::string& name) {
  const double k = c.height_m / 1.736;
  EXPECT_NEAR(b.length_m, k * 0.820, k * 2 * 0.232 + 1e-9) << name;
  EXPECT_NEAR(b.width_m, k * 0.681, k * 2 * 0.153 + 1e-9) << name;
  EXPECT_NEAR(b.height_m, k * 1.736, k * 2 * 0.128 + 1e-9) << name;
}

void PrintTo(const VruCase& c, std::ostream* os) { *os << c.scenario; }  // for ctest's listing

class VruScenario : public ::testing::TestWithParam<VruCase> {};

TEST_P(VruScenario, BodiesInGroundTruthWithPointsOnThem) {
  const VruCase& c = GetParam();
  SimulatedRun run(loadScenario(c.scenario));
  SimFrame f;
  int seen = 0, with_points = 0, frames = 0;
  std::map<std::string, Eigen::Vector3d> size_of;  // a person keeps one size
  for (; frames < 60 && run.next(f); ++frames) {
    for (const GroundTruthObject& o : f.gt.objects) {
      if (o.cls != c.cls) continue;
      ++seen;
      with_points += o.points_on_object > 0;
      if (o.name.rfind(c.flow, 0) != 0) continue;
      if (c.cls == ObjectClass::kPedestrian) {
        expectPersonLabel(o.box_world, c, o.name);
        const auto [it, fresh] = size_of.emplace(o.name, o.box_world.size_m());
        if (!fresh) {
          EXPECT_EQ(it->second, o.box_world.size_m()) << o.name;
        }
      } else {
        EXPECT_NEAR(o.box_world.length_m, c.length_m, 1e-9) << o.name;
        EXPECT_NEAR(o.box_world.width_m, c.width_m, 1e-9) << o.name;
        EXPECT_NEAR(o.box_world.height_m, c.height_m, 1e-9) << o.name;
      }
      // Flat net (z = 0): the body stands on the road.
      EXPECT_NEAR(o.box_world.center_m.z() - 0.5 * o.box_world.height_m, 0.0, 1e-6) << o.name;
      EXPECT_FALSE(o.parked);
    }
  }
  ASSERT_EQ(frames, 60);
  EXPECT_GT(seen, 60) << "expected several " << toString(c.cls) << "s per frame";
  EXPECT_GT(with_points, seen / 4) << "the LiDAR should see a good share of them";
  if (c.cls == ObjectClass::kPedestrian) {  // drawn per person: not all alike
    ASSERT_GE(size_of.size(), 2u);
    EXPECT_NE(size_of.begin()->second, size_of.rbegin()->second);
  }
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
