// Object evidence the ego trusts (joint.decouple_ego_above_aspect_change_rad, ego_trust.hpp): the
// aspect change of a track over its window, and the re-binding of its ego edges to held copies.

#include <cmath>
#include <map>
#include <vector>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "joint_ego_deviation.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/max_mixture_perception_factor.hpp"
#include "slammot/joint/ego_trust.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "synthetic_joint_sequence.hpp"

namespace slammot {
namespace {

ObjectNode nodeAt(int frame, double x, double y, int detection_index, double yaw = 0.0) {
  ObjectNode n;
  n.frame_index = frame;
  n.stamp_s = 0.1 * frame;
  n.pose = {x, y, 0.8, yaw};
  n.detection_index = detection_index;
  return n;
}

/// The ego drives along +x at 10 m/s from the origin; frame k at x = k.
SensorAtFrame egoAlongX(int frames) {
  return [frames](int k) -> std::optional<Eigen::Vector3d> {
    if (k < 0 || k >= frames) return std::nullopt;
    return Eigen::Vector3d(static_cast<double>(k), 0.0, 1.7);
  };
}

TEST(EgoTrust, AspectIsTheSensorsDirectionInTheObjectsFrame) {
  // Object heading +y, sensor straight behind it: seen from behind.
  EXPECT_NEAR(std::abs(aspectAngle({0.0, -5.0, 1.7}, {0.0, 0.0, 0.8, M_PI / 2.0})), M_PI, 1e-12);
  // Sensor on the object's left.
  EXPECT_NEAR(aspectAngle({-3.0, 0.0, 1.7}, {0.0, 0.0, 0.8, -M_PI / 2.0}), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(aspectAngle({4.0, 4.0, 0.0}, {0.0, 0.0, 0.0, M_PI / 4.0}), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(aspectAngle({1.0, 2.0, 0.0}, {1.0, 2.0, 5.0, 0.0})), M_PI, 1e-12);
}

TEST(EgoTrust, ParkedCarBesideTheEgoTurnsItsAspect) {
  Track parked;  // 6 m left of the ego's path at x = 4: passed within the window
  for (int k = 0; k < 5; ++k) parked.nodes.push_back(nodeAt(k, 4.0, 6.0, k));
  const double expected = std::atan2(6.0, 4.0) - std::atan2(6.0, 0.0);  // line of sight turns
  EXPECT_NEAR(aspectChange(parked, egoAlongX(5)), std::abs(expected), 1e-12);
  EXPECT_GT(aspectChange(parked, egoAlongX(5)), 0.5);
}

TEST(EgoTrust, CarDrivingAlongsideKeepsItsAspect) {
  Track alongside;  // same speed and heading as the ego, 15 m ahead and 4 m left
  for (int k = 0; k < 5; ++k) alongside.nodes.push_back(nodeAt(k, 15.0 + k, 4.0, k));
  EXPECT_NEAR(aspectChange(alongside, egoAlongX(5)), 0.0, 1e-12);
}

TEST(EgoTrust, TurningCarTurnsItsAspectFromASteadyLineOfSight) {
  Track turning;  // 20 m ahead of a standing sensor, turning by 0.05 rad a frame
  for (int k = 0; k < 5; ++k) turning.nodes.push_back(nodeAt(k, 20.0, 0.0, k, 0.05 * k));
  const SensorAtFrame standing = [](int) -> std::optional<Eigen::Vector3d> {
    return Eigen::Vector3d::Zero();
  };
  EXPECT_NEAR(aspectChange(turning, standing), 0.2, 1e-12);
}

TEST(EgoTrust, OnlyStatesWithADetectionAndAKnownSensorCount) {
  Track t;
  t.nodes.push_back(nodeAt(0, 4.0, 6.0, -1));  // predicted only: ignored
  t.nodes.push_back(nodeAt(1, 4.0, 6.0, 3));
  t.nodes.push_back(nodeAt(9, 4.0, 6.0, 0));  // newest; its sensor is known below
  const SensorAtFrame sensor = [](int k) -> std::optional<Eigen::Vector3d> {
    if (k == 0) return Eigen::Vector3d(-100.0, 0.0, 0.0);
    if (k == 1) return Eigen::Vector3d(1.0, 0.0, 0.0);
    if (k == 9) return Eigen::Vector3d(4.0, 0.0, 0.0);
    return std::nullopt;
  };
  EXPECT_NEAR(aspectChange(t, sensor), std::atan2(6.0, 0.0) - std::atan2(6.0, 3.0), 1e-12);
  const SensorAtFrame newest_unknown = [](int) -> std::optional<Eigen::Vector3d> {
    return std::nullopt;
  };
  EXPECT_EQ(aspectChange(t, newest_unknown), 0.0);
  Track single;
  single.nodes.push_back(nodeAt(0, 4.0, 6.0, 0));
  EXPECT_EQ(aspectChange(single, egoAlongX(5)), 0.0);
}

/// A held perception factor of a detection 10 m ahead of the ego, on one object state.
MaxMixturePerceptionFactor* detectionAhead() {
  Box3 b;
  b.center_m = {10.0, 0.0, 0.8};
  b.length_m = 4.5;
  b.width_m = 1.8;
  b.height_m = 1.6;
  return MaxMixturePerceptionFactor::Create(
      {makePerceptionComponent(0, b, 0.01 * Eigen::Matrix4d::Identity(), 1.0)}, 1.0,
      std::numeric_limits<double>::infinity());
}

TEST(EgoTrust, HeldTrackIsEstimatedOnTheEgoButDoesNotMoveIt) {
  EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  EgoPoseBlock held = ego;
  ceres::Problem problem;
  problem.AddParameterBlock(ego.data(), kEgoPoseSize);
  problem.AddParameterBlock(held.data(), kEgoPoseSize);
  problem.SetParameterBlockConstant(held.data());
  Track t;
  t.nodes.push_back(nodeAt(0, 11.0, 0.5, 0));  // 1 m and 0.5 m off the detection
  MaxMixturePerceptionFactor* factor = detectionAhead();
  problem.AddResidualBlock(factor, nullptr, t.nodes[0].pose.data(), ego.data());
  const HeldEgoBlock held_block = [&](const double* b) {
    return b == ego.data() ? held.data() : nullptr;
  };
  EXPECT_EQ(holdEgoOfTrack(problem, t, held_block), 1);
  EXPECT_EQ(holdEgoOfTrack(problem, t, held_block), 0);  // already on the copy
  std::vector<ceres::ResidualBlockId> on_ego;
  problem.GetResidualBlocksForParameterBlock(ego.data(), &on_ego);
  EXPECT_TRUE(on_ego.empty());
  EXPECT_EQ(problem.NumResidualBlocks(), 1);
  // The factor is the same object (a pointer held elsewhere, as the object window holds it, stays
  // valid) and the solve moves the object onto the detection, the ego not at all.
  EXPECT_EQ(factor->components().size(), 1u);
  ceres::Solver::Options options;
  options.max_num_iterations = 20;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_NEAR(t.nodes[0].pose[0], 10.0, 1e-6);
  EXPECT_NEAR(t.nodes[0].pose[1], 0.0, 1e-6);
  for (int i = 0; i < kEgoPoseSize; ++i) EXPECT_EQ(ego[i], held[i]);
}

TEST(EgoTrust, OtherFactorsOfTheTrackAreLeftAlone) {
  EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  ceres::Problem problem;
  problem.AddParameterBlock(ego.data(), kEgoPoseSize);
  Track t;
  t.nodes.push_back(nodeAt(0, 11.0, 0.5, 0));
  problem.AddResidualBlock(detectionAhead(), nullptr, t.nodes[0].pose.data(), ego.data());
  // No held copy for this block: nothing is re-bound.
  const HeldEgoBlock none = [](const double*) -> double* { return nullptr; };
  EXPECT_EQ(holdEgoOfTrack(problem, t, none), 0);
  std::vector<ceres::ResidualBlockId> on_ego;
  problem.GetResidualBlocksForParameterBlock(ego.data(), &on_ego);
  EXPECT_EQ(on_ego.size(), 1u);
  Track absent;  // its states are not in the problem
  absent.nodes.push_back(nodeAt(0, 1.0, 1.0, 0));
  EXPECT_EQ(holdEgoOfTrack(problem, absent, none), 0);
}

TEST(EgoTrust, ThresholdIsValidated) {
  JointConfig jc;
  EXPECT_NO_THROW(validateJointConfig(jc));
  jc.decouple_ego_above_aspect_change_rad = 0.0;  // off
  EXPECT_NO_THROW(validateJointConfig(jc));
  jc.decouple_ego_above_aspect_change_rad = -0.1;
  EXPECT_THROW(validateJointConfig(jc), std::invalid_argument);
  jc.decouple_ego_above_aspect_change_rad = 4.0;
  EXPECT_THROW(validateJointConfig(jc), std::invalid_argument);
  jc.decouple_ego_above_aspect_change_rad = std::nan("");
  EXPECT_THROW(validateJointConfig(jc), std::invalid_argument);
}

using test::maxDeviationFromOdometry;

// On the backend: cars crossing in front of the ego inform it without the rule and not at all
// with a threshold under any aspect change (every ego edge of theirs is then on a held copy);
// cars driving beside the ego (a steady aspect) still inform it at the default threshold.
TEST(EgoTrust, TurningAspectsAreHeldOffTheEgoOnTheBackend) {
  test::JointScenario s;
  s.frames = 40;
  s.step_bias << 0.0, 0.0, 0.0, 0.0, 0.0, 0.001;
  s.step_sigma << 0.01, 0.01, 0.0, 0.0, 0.0, 0.0005;
  s.reported_sigma << 0.03, 0.03, 0.01, 0.001, 0.001, 0.003;
  s.detection_confidence = 0.99;
  s.objects = {{{25.0, -12.0}, M_PI / 2.0, 8.0}, {{30.0, 12.0}, -M_PI / 2.0, 8.0}};
  const auto crossing = test::makeJointSequence(s);
  JointConfig jc;
  test::noCeilings(jc);
  jc.couple_ego_min_track_hits = 0;
  jc.decouple_ego_above_aspect_change_rad = 0.0;
  EXPECT_GT(maxDeviationFromOdometry(jc, crossing), 1e-3);
  jc.decouple_ego_above_aspect_change_rad = 1e-9;
  EXPECT_LT(maxDeviationFromOdometry(jc, crossing), 1e-6);
  jc.decouple_ego_above_aspect_change_rad = JointConfig{}.decouple_ego_above_aspect_change_rad;
  s.objects = {{{15.0, 4.0}, 0.0, 12.0}, {{25.0, -4.0}, 0.0, 9.0}};
  EXPECT_GT(maxDeviationFromOdometry(jc, test::makeJointSequence(s)), 1e-3);
}

}  // namespace
}  // namespace slammot
