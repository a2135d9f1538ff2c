// The fixed-lag object window: external Problem contract, flat size, ego block as a variable.

#include <random>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/object_window.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

TEST(ObjectWindow, RequiresTheEgoBlocksInTheCallersProblem) {
  ObjectWindow w(trackerConfigFor(TrackerMethod::kConf));
  EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  w.beginFrame(0, 0.0, {}, ego.data());
  ceres::Problem problem;
  EXPECT_THROW(w.addToProblem(problem), std::logic_error);
  problem.AddParameterBlock(ego.data(), kEgoPoseSize, makeEgoPoseManifold().release());
  EXPECT_NO_THROW(w.addToProblem(problem));
  EgoPoseBlock ego2 = ego;
  EXPECT_THROW(w.beginFrame(1, 0.0, {}, ego2.data()), std::invalid_argument);  // stamp must grow
}

TEST(ObjectWindow, GraphSizeIsFlatInSequenceLength) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  FactorGraphTracker tracker(cfg);
  std::vector<test::SyntheticTarget> targets;
  for (int i = 0; i < 4; ++i) {
    targets.push_back({[i](double t) { return test::carBox(-20.0 + 8.0 * t, 5.0 * i, 0.0); }});
  }
  std::mt19937 rng(3);
  std::vector<int> sizes;
  for (int k = 0; k < 40; ++k) {
    const auto dets = test::detectTargets(targets, k, 0.1, Eigen::Isometry3d::Identity(), rng);
    tracker.update(dets, Eigen::Isometry3d::Identity(), 0.1 * k);
    sizes.push_back(tracker.window().lastResidualBlockCount());
  }
  // 4 tracks x (W-1) x (motion + velocity + perception) once the window is full.
  const int expected = 4 * (cfg.window.window_frames - 1) * 3;
  EXPECT_EQ(sizes[15], expected);
  EXPECT_EQ(sizes[39], expected);
  EXPECT_EQ(tracker.window().frames().size(), static_cast<std::size_t>(cfg.window.window_frames));
}

TEST(ObjectWindow, EgoBlockCanBeAVariableOfTheSameProblem) {
  // Joint-graph use: the ego block of frame 1 is free in the same problem. A parked object whose
  // window anchor is fixed is seen 0.5 m closer, so the free ego block must move 0.5 m forward.
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  ObjectWindow w(cfg);
  std::vector<EgoPoseBlock> egos(2, toEgoPoseBlock(Eigen::Isometry3d::Identity()));
  Detection d;
  d.box_sensor = test::carBox(10.0, 0.0, 0.0);
  d.confidence = 0.9;
  w.beginFrame(0, 0.0, {d}, egos[0].data());
  Track t;
  t.id = 1;
  t.size_m = {4.5, 1.8, 1.6};
  t.velocity_initialised = true;
  t.hits = 3;
  t.confirmed = true;
  t.nodes.push_back({0, 0.0, {10.0, 0.0, 0.8, 0.0}, {0.0, 0.0}, 0});
  w.tracks().push_back(t);
  d.box_sensor = test::carBox(9.5, 0.0, 0.0);
  w.beginFrame(1, 0.1, {d}, egos[1].data());
  ceres::Problem problem;
  for (auto& e : egos)
    problem.AddParameterBlock(e.data(), kEgoPoseSize, makeEgoPoseManifold().release());
  problem.SetParameterBlockConstant(egos[0].data());
  w.addToProblem(problem);
  ceres::Solver::Options o;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary s;
  ceres::Solve(o, &problem, &s);
  EXPECT_FALSE(w.resolveAssociations());
  EXPECT_EQ(w.currentAssociations()[0], 0);
  EXPECT_NEAR(egos[1][0], 0.5, 0.05);
  EXPECT_NEAR(w.tracks()[0].current().pose[0], 10.0, 0.05);
}

}  // namespace
}  // namespace slammot
