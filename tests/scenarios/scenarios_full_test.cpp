// Every committed scenario run for its whole duration: the ego stays in the net throughout,
// nothing jumps, traffic passes near the ego and gets occluded for 5-20 frames at a time. Prints
// the per-scenario figures (GT objects in range, occlusion events) for the suite's docs.

#include <cstdio>

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include "scenario_list.hpp"
#include "scenario_stats.hpp"

namespace slammot::sim {
namespace {

/// What a scenario must show beyond the common checks (the occlusion suite's purpose).
struct Requirement {
  int min_occlusions_5_20 = 1;
  double min_mean_gt = 3.0;   ///< GT objects in range per frame, on average.
  int min_sumo_vehicles = 0;  ///< Peak number of vehicles in the whole simulation.
  /// Largest centre step beyond what speed and turning explain. Lane changes over
  /// lanechange.duration move ~0.11 m/step sideways on top of the speed; SUMO's striping
  /// pedestrian model moves persons by up to ~1 m in one step on junction walking areas (path
  /// segments switch there; measured with SUMO 1.15, stripe width 0.5-1 m does not remove it).
  double max_excess_step_m = 0.2;
};

Requirement requirementFor(const std::string& name) {
  if (name == "smoke") return {0, 3.0, 0};  // 10 s: the truck hides the lead car the whole time
  if (name == "dense-grid") return {4, 15.0, 100};
  if (name == "parked-street") return {20, 30.0, 0};
  if (name == "intersection-occlusion") return {5, 6.0, 0};
  // VRU scenarios: a body hidden behind a bus or truck stays hidden for more than 20 frames.
  if (name == "ped-bus-crossing" || name == "school-crossing") return {1, 10.0, 0, 1.1};
  if (name == "cyclist-truck-turn") return {1, 6.0, 0};
  return {3, 6.0, 0};
}

class EveryScenarioFull : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScenarioFull, RunsItsDurationSmoothlyWithOcclusions) {
  const Scenario scenario = loadScenario(GetParam());
  SimulatedRun run(scenario);
  slammot::test::ScenarioStatsCollector collect;
  SimFrame f;
  int peak_vehicles = 0;
  while (run.next(f)) {
    collect.add(f);
    peak_vehicles = std::max(peak_vehicles, libsumo::Vehicle::getIDCount());
  }
  const slammot::test::ScenarioStats s = collect.finish();
  std::printf(
      "[scenario] %s: frames %d, GT in range mean %.1f max %d, objects %d, hidden events %d, "
      "occlusions 5-20 frames (<= 80 m) %d, longest %d, peak SUMO vehicles %d, "
      "max excess step %.3f m (%s)\n",
      GetParam().c_str(), s.frames, s.meanGtInRange(), s.gt_in_range_max, s.distinct_objects,
      s.hidden_events, s.occlusion_events_5_20, s.longest_occlusion_frames, peak_vehicles,
      s.max_excess_step_m, s.max_excess_object.c_str());

  EXPECT_EQ(s.frames, run.frameCount()) << "the ego left the net before the end of the run";
  EXPECT_LE(s.first_stamp_s, 1.0);
  const Requirement req = requirementFor(GetParam());
  EXPECT_LT(s.max_excess_step_m, req.max_excess_step_m) << s.max_excess_object << " jumps";
  EXPECT_LT(s.max_ego_step_m, 2.0);  // 20 m/s: no ego in the suite is faster
  EXPECT_GE(s.occlusion_events_5_20, req.min_occlusions_5_20);
  EXPECT_GE(s.meanGtInRange(), req.min_mean_gt);
  EXPECT_GE(peak_vehicles, req.min_sumo_vehicles);
}

INSTANTIATE_TEST_SUITE_P(Committed, EveryScenarioFull,
                         ::testing::ValuesIn(slammot::test::committedScenarios()),
                         slammot::test::scenarioParamName);

}  // namespace
}  // namespace slammot::sim
