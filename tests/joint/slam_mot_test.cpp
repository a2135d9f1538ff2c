// The pipeline end to end on synthetic sweeps (real LidarOdometry on an analytic street, moving
// cars as extra boxes, detections from their true boxes): every method, empty scans and frames
// without detections, tracking-only mode with given poses, bad input.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/joint/dynamic_boxes.hpp"
#include "slammot/pipeline/slam_mot.hpp"
#include "synthetic_joint_sequence.hpp"
#include "synthetic_scene.hpp"

namespace slammot {
namespace {

using test::ConstantVelocityObject;

struct Drive {
  std::vector<Frame> frames;
  std::vector<Eigen::Isometry3d> T_start_ego;  ///< True poses relative to the first one.
};

/// 10 m/s along the street; two cars overtaking in the neighbouring lanes.
Drive makeDrive(int n) {
  const auto scene = test::makeStreetScene(5, 80.0);
  test::ScanPattern pattern;
  pattern.rings = 32;
  pattern.azimuth_steps = 720;
  const std::vector<ConstantVelocityObject> cars = {{{12.0, 2.0}, 0.0, 13.0},
                                                    {{-6.0, -2.5}, 0.0, 14.0}};
  std::mt19937 rng(3);
  Drive d;
  auto pose = [](double t) { return poseFromXyzRpy(10.0 * t, 0.0, 1.73, 0.0, 0.0, 0.0); };
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k;
    std::vector<Box3> boxes;
    for (const auto& c : cars) boxes.push_back(c.boxAt(t));
    Frame f;
    f.index = k;
    f.stamp_s = t;
    f.points = test::castSweep(scene, pose, t, pattern, rng, boxes);
    for (const Box3& b : boxes) {
      Detection det;
      det.box_sensor = transformBox(pose(t).inverse(), b);
      det.confidence = 0.9;
      det.raw_score = 0.9;
      f.detections.push_back(det);
    }
    d.frames.push_back(std::move(f));
    d.T_start_ego.push_back(pose(0.0).inverse() * pose(t));
  }
  return d;
}

const Drive& drive() {
  static const Drive d = makeDrive(24);
  return d;
}

TEST(SlamMot, EveryMethodTracksAndFollowsTheEgo) {
  for (const char* name : {"conf", "conf-pred", "fg3dmot", "ab3dmot", "separate"}) {
    SCOPED_TRACE(name);
    SlamMot pipeline(slamMotConfigFor(*parsePipelineMethod(name)));
    SlamMotFrameResult r;
    for (const Frame& f : drive().frames) {
      r = pipeline.process(f);
      EXPECT_TRUE(r.solve_ok);
      EXPECT_GE(r.timings.core_ms, r.timings.odometry_ms);
    }
    EXPECT_LT((r.T_world_ego.translation() - drive().T_start_ego.back().translation()).norm(), 0.3);
    EXPECT_EQ(r.tracks.size(), 2u);
    for (const TrackOutput& t : r.tracks) EXPECT_NEAR(t.speed_mps, 13.5, 1.5);
    ASSERT_TRUE(pipeline.lastOdometry().has_value());
    EXPECT_GT(pipeline.lastOdometry()->points_dynamic, 0);  // car points left out of registration
  }
}

TEST(SlamMot, EmptyScansAndFramesWithoutDetectionsStillGiveOutput) {
  SlamMot pipeline(slamMotConfigFor(PipelineMethod::kConf));
  for (const Frame& original : drive().frames) {
    Frame f = original;
    if (f.index == 10 || f.index == 11) f.points.clear();
    if (f.index >= 14 && f.index <= 16) f.detections.clear();
    const SlamMotFrameResult r = pipeline.process(f);
    EXPECT_EQ(r.frame_index, f.index);
    EXPECT_TRUE(isValidPose(r.T_world_ego)) << f.index;
    if (f.index == 10) {
      EXPECT_FALSE(r.odometry_converged);
    }
    if (f.index == 15) {
      EXPECT_EQ(r.tracks.size(), 2u);  // predicted through the gap
    }
    if (f.index == 23) {
      EXPECT_LT((r.T_world_ego.translation() - drive().T_start_ego.back().translation()).norm(),
                0.5);
      EXPECT_EQ(r.tracks.size(), 2u);
    }
  }
}

TEST(SlamMot, GivenPosesSkipTheOdometry) {
  for (const char* name : {"conf", "ab3dmot", "separate"}) {
    SCOPED_TRACE(name);
    SlamMot pipeline(slamMotConfigFor(*parsePipelineMethod(name)));
    SlamMotFrameResult r;
    for (std::size_t k = 0; k < drive().frames.size(); ++k) {
      Frame f = drive().frames[k];
      f.points.clear();  // replay without scans
      r = pipeline.process(f, &drive().T_start_ego[k]);
      EXPECT_LT((r.T_world_ego.translation() - drive().T_start_ego[k].translation()).norm(), 1e-9);
      EXPECT_EQ(r.timings.odometry_ms, 0.0);
    }
    EXPECT_EQ(r.tracks.size(), 2u);
    EXPECT_FALSE(pipeline.lastOdometry().has_value());
  }
}

TEST(SlamMot, RejectsBadInputWithAClearError) {
  SlamMot pipeline(slamMotConfigFor(PipelineMethod::kConf));
  pipeline.process(drive().frames[0]);
  EXPECT_THROW(pipeline.process(drive().frames[0]), std::invalid_argument);  // stamp repeats
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose(0, 3) = std::nan("");
  EXPECT_THROW(pipeline.process(drive().frames[1], &nan_pose), std::invalid_argument);
  SlamMotConfig bad = slamMotConfigFor(PipelineMethod::kConf);
  bad.joint.window_keyframes = 0;
  EXPECT_THROW(SlamMot{bad}, std::invalid_argument);
}

TEST(PipelineMethod, ParsesEveryName) {
  for (const char* n : {"conf", "conf-pred", "fg3dmot", "ab3dmot", "separate"}) {
    const auto m = parsePipelineMethod(n);
    ASSERT_TRUE(m.has_value()) << n;
    EXPECT_EQ(toString(*m), n);
  }
  EXPECT_FALSE(parsePipelineMethod("joint").has_value());
  EXPECT_TRUE(usesJointSolve(PipelineMethod::kFg3dmot));
  EXPECT_FALSE(usesJointSolve(PipelineMethod::kSeparate));
  EXPECT_EQ(slamMotConfigFor(PipelineMethod::kConfPred).tracker.method, TrackerMethod::kConfPred);
}

TEST(DynamicBoxes, TracksArePredictedIntoTheNewScan) {
  TrackOutput t;
  t.box_world.center_m = {20.0, 3.0, 0.8};
  t.box_world.length_m = 4.5;
  t.box_world.width_m = 1.8;
  t.box_world.height_m = 1.6;
  t.speed_mps = 10.0;
  Detection weak;
  weak.box_sensor = t.box_world;
  weak.confidence = 0.1;
  Detection strong = weak;
  strong.confidence = 0.8;
  const Eigen::Isometry3d T_world_ego = poseFromXyzRpy(1.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  const auto boxes =
      dynamicBoxesSensor({t}, 0.0, {weak, strong}, 0.1, T_world_ego, DynamicBoxOptions{});
  ASSERT_EQ(boxes.size(), 2u);  // the track and the confident detection
  EXPECT_LT((boxes[0].center_m - Eigen::Vector3d(20.0, 3.0, 0.8)).norm(),
            1e-9);  // +1 m, seen from +1 m
  DynamicBoxOptions none;
  none.from_tracks = false;
  none.from_detections = false;
  EXPECT_TRUE(dynamicBoxesSensor({t}, 0.0, {strong}, 0.1, T_world_ego, none).empty());
}

}  // namespace
}  // namespace slammot
