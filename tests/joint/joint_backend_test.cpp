// The joint backend on synthetic sequences (no simulator): drift reduction and velocity
// convergence, asynchronous measurements, robustness to bad input, tracking-only mode, batch pass.

#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "synthetic_joint_sequence.hpp"

namespace slammot {
namespace {

using test::ConstantVelocityObject;
using test::JointScenario;
using test::JointSequenceFrame;
using test::makeJointSequence;

/// Straight drive with a heading drift (the dominant LiDAR-odometry error) plus noise; two cars
/// with constant velocity in the neighbouring lanes, detected with noise every frame.
JointScenario headingDriftScenario() {
  JointScenario s;
  s.frames = 150;
  s.step_bias << 0.0, 0.0, 0.0, 0.0, 0.0, 0.001;  // 1 mrad per frame
  s.step_sigma << 0.01, 0.01, 0.0, 0.0, 0.0, 0.0005;
  s.reported_sigma << 0.03, 0.03, 0.01, 0.001, 0.001, 0.003;
  s.objects = {ConstantVelocityObject{{15.0, 4.0}, 0.0, 12.0},
               ConstantVelocityObject{{25.0, -4.0}, 0.0, 9.0}};
  s.detection_confidence = 0.99;
  return s;
}

double translationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

std::vector<JointStepResult> run(JointBackend& backend,
                                 const std::vector<JointSequenceFrame>& seq) {
  std::vector<JointStepResult> out;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    out.push_back(backend.step(seq[k].odometry, seq[k].detections, static_cast<int>(k)));
  }
  return out;
}

/// Speed of the output track nearest (in the sensor frame) to the true object, or NaN.
double speedNear(const JointStepResult& r, const JointSequenceFrame& f, std::size_t object) {
  const Eigen::Vector3d truth_ego = f.T_world_ego_true.inverse() * f.objects_true[object].center_m;
  double best = 3.0;
  double speed = std::numeric_limits<double>::quiet_NaN();
  for (const TrackOutput& t : r.tracks) {
    const double d = (r.T_world_ego.inverse() * t.box_world.center_m - truth_ego).head<2>().norm();
    if (d < best) {
      best = d;
      speed = t.speed_mps;
    }
  }
  return speed;
}

TEST(JointBackend, MovingObjectsReduceHeadingDriftAndVelocitiesConverge) {
  const JointScenario s = headingDriftScenario();
  const auto seq = makeJointSequence(s);
  JointConfig jc;
  jc.couple_ego_min_track_hits = 0;  // the coupling itself, from each track's second detection
  test::noCeilings(jc);
  JointBackend backend(trackerConfigFor(TrackerMethod::kConf), jc);
  const auto out = run(backend, seq);
  double odom_mean = 0.0, joint_mean = 0.0;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    odom_mean +=
        translationError(seq[k].odometry.T_world_ego, seq[k].T_world_ego_true) / seq.size();
    joint_mean += translationError(out[k].T_world_ego, seq[k].T_world_ego_true) / seq.size();
    EXPECT_TRUE(out[k].solve_ok) << k << ": " << out[k].solve_message;
  }
  const double odom_final =
      translationError(seq.back().odometry.T_world_ego, seq.back().T_world_ego_true);
  const double joint_final = translationError(out.back().T_world_ego, seq.back().T_world_ego_true);
  // Measured: odometry 11.2 m final / 3.8 m mean; joint 8.95 m / 3.0 m (about 20 % lower).
  EXPECT_GT(odom_final, 8.0);
  EXPECT_LT(joint_final, 0.85 * odom_final) << "odometry " << odom_final;
  EXPECT_LT(joint_mean, 0.9 * odom_mean) << "odometry " << odom_mean;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = seq.size() - 30; k < seq.size(); ++k) {
      const double v = speedNear(out[k], seq[k], i);
      ASSERT_TRUE(std::isfinite(v)) << "object " << i << " not tracked at frame " << k;
      sum += v;
      ++n;
    }
    EXPECT_NEAR(sum / n, s.objects[i].speed_mps, 0.3) << "object " << i;
  }
}

TEST(JointBackend, AsynchronousDetectionLandsWhereTheRelativeOdometryPutsIt) {
  TrackerConfig tc = trackerConfigFor(TrackerMethod::kConf);
  JointBackend backend(tc, JointConfig{});
  OdometryResult kf;
  kf.stamp_s = 0.0;
  kf.converged = true;
  kf.is_keyframe = true;
  kf.keyframe_index = 0;
  const JointStepResult r0 = backend.step(kf, {}, 0);
  const double* kf_block = backend.objects().currentFrame().ego_block;

  OdometryResult nk;
  nk.stamp_s = 0.1;
  nk.converged = true;
  nk.keyframe_index = 0;
  nk.T_kf_ego = poseFromXyzRpy(1.0, 0.2, 0.0, 0.0, 0.0, 0.1);
  nk.T_world_ego = poseFromXyzRpy(50.0, 50.0, 0.0, 0.0, 0.0, 1.0);  // ignored: T_kf_ego is used
  Detection d;
  d.box_sensor.center_m = {10.0, -1.0, 0.8};
  d.box_sensor.length_m = 4.5;
  d.box_sensor.width_m = 1.8;
  d.box_sensor.height_m = 1.6;
  d.box_sensor.yaw_rad = 0.3;
  d.confidence = 0.9;
  const JointStepResult r1 = backend.step(nk, {d}, 1);
  EXPECT_FALSE(r1.is_keyframe);
  EXPECT_EQ(r1.keyframe_serial, r0.keyframe_serial);
  const WindowFrame& f = backend.objects().currentFrame();
  EXPECT_EQ(f.ego_block, kf_block);  // tied to the keyframe, not to a pose of its own
  ASSERT_EQ(f.detections.size(), 1u);
  const Eigen::Vector3d expected_kf = nk.T_kf_ego * d.box_sensor.center_m;
  EXPECT_LT((f.detections[0].box_sensor.center_m - expected_kf).norm(), 1e-9);
  EXPECT_NEAR(f.detections[0].box_sensor.yaw_rad, 0.4, 1e-9);
  EXPECT_LT(translationError(r1.T_world_ego, nk.T_kf_ego), 1e-6);
  // The track it starts sits where keyframe pose * T_kf_ego puts the detection.
  ASSERT_EQ(backend.objects().tracks().size(), 1u);
  const Eigen::Vector3d world = fromEgoPoseBlock(kf_block) * expected_kf;
  EXPECT_LT((backend.objects().tracks()[0].boxWorld().center_m - world).norm(), 1e-6);
}

TEST(JointBackend, BadInputDoesNotCorruptLaterFrames) {
  const JointScenario s = headingDriftScenario();
  const auto clean = makeJointSequence(s);
  auto bad = clean;
  bad[60].odometry.T_world_ego.translation().x() = std::nan("");  // unusable odometry
  bad[60].odometry.T_prevkf_kf.translation().y() = std::nan("");
  Detection wild = bad[61].detections.front();
  wild.box_sensor.center_m = {1e30, -1e30, 0.0};  // absurd but finite
  bad[61].detections.push_back(wild);
  Detection nan_det = bad[62].detections.front();
  nan_det.box_sensor.yaw_rad = std::nan("");
  bad[62].detections.push_back(nan_det);
  bad[64].odometry.covariance_prevkf_kf(0, 0) = std::numeric_limits<double>::infinity();
  bad[66].detections.front().box_sensor.center_m.y() += 6.0;  // a gross outlier of object 0

  JointConfig jc;
  test::noCeilings(jc);
  JointBackend a(trackerConfigFor(TrackerMethod::kConf), jc);
  JointBackend b(trackerConfigFor(TrackerMethod::kConf), jc);
  const auto ra = run(a, clean);
  const auto rb = run(b, bad);
  EXPECT_FALSE(rb[60].odometry_valid);
  for (std::size_t k = 0; k < rb.size(); ++k) {
    ASSERT_TRUE(isValidPose(rb[k].T_world_ego)) << k;
    for (const TrackOutput& t : rb[k].tracks) ASSERT_TRUE(t.box_world.allFinite()) << k;
  }
  for (std::size_t k = 80; k < rb.size(); ++k) {
    EXPECT_LT(translationError(ra[k].T_world_ego, rb[k].T_world_ego), 0.5) << k;
    std::map<int, Eigen::Vector3d> ta, tb;
    // Tracks as seen from each run's own ego pose (the world frames differ by the ego estimate).
    for (const TrackOutput& t : ra[k].tracks)
      ta[t.id] = ra[k].T_world_ego.inverse() * t.box_world.center_m;
    for (const TrackOutput& t : rb[k].tracks)
      tb[t.id] = rb[k].T_world_ego.inverse() * t.box_world.center_m;
    ASSERT_EQ(ta.size(), tb.size()) << k;
    for (const auto& [id, c] : ta) {
      ASSERT_TRUE(tb.count(id)) << "frame " << k << " lost track " << id;
      EXPECT_LT((tb[id] - c).norm(), 0.3) << k;
    }
  }
}

TEST(JointBackend, RejectedSolveKeepsTheOdometryStateAndLaterFramesGoOn) {
  JointScenario s = headingDriftScenario();
  s.frames = 40;
  const auto seq = makeJointSequence(s);
  JointConfig jc;
  jc.max_ego_correction_m = 1e-12;   // every solve that moves the ego is vetoed
  jc.couple_ego_min_track_hits = 0;  // tracks move the ego from their second detection
  JointBackend backend(trackerConfigFor(TrackerMethod::kConf), jc);
  const auto out = run(backend, seq);
  int rejected = 0;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    rejected += out[k].solve_ok ? 0 : 1;
    if (!out[k].solve_ok) {
      EXPECT_FALSE(out[k].solve_message.empty());
    }
    EXPECT_LT(translationError(out[k].T_world_ego, seq[k].odometry.T_world_ego), 1e-6) << k;
  }
  EXPECT_GT(rejected, 10);
  EXPECT_EQ(out.back().tracks.size(), 2u);  // tracking continues on the kept (predicted) states
}

TEST(JointBackend, FramesWithoutDetectionsStillProduceOutput) {
  JointScenario s = headingDriftScenario();
  s.frames = 60;
  auto seq = makeJointSequence(s);
  for (int k = 30; k < 36; ++k) seq[k].detections.clear();
  JointBackend backend(trackerConfigFor(TrackerMethod::kConf), JointConfig{});
  const auto out = run(backend, seq);
  for (int k = 30; k < 36; ++k) {
    EXPECT_EQ(out[k].tracks.size(), 2u) << k;
    for (const TrackOutput& t : out[k].tracks) EXPECT_FALSE(t.updated);
    EXPECT_TRUE(isValidPose(out[k].T_world_ego));
  }
  EXPECT_EQ(out.back().tracks.size(), 2u);
  for (const TrackOutput& t : out.back().tracks) EXPECT_TRUE(t.updated);
}

TEST(JointBackend, GivenPosesAreHeldExactly) {
  JointScenario s = headingDriftScenario();
  s.frames = 30;
  const auto seq = makeJointSequence(s);
  JointBackend backend(trackerConfigFor(TrackerMethod::kFg3dmot), JointConfig{});
  JointStepResult last;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    last = backend.stepWithGivenPose(seq[k].T_world_ego_true, seq[k].detections,
                                     static_cast<int>(k), k * s.dt_s);
    EXPECT_LT(translationError(last.T_world_ego, seq[k].T_world_ego_true), 1e-12);
  }
  EXPECT_EQ(last.tracks.size(), 2u);
  EXPECT_THROW(backend.stepWithGivenPose(seq[0].T_world_ego_true, {}, 99, 0.0),
               std::invalid_argument);
}

TEST(JointBackend, FullBatchSmoothingGivesOnePosePerFrame) {
  JointScenario s = headingDriftScenario();
  s.frames = 80;
  const auto seq = makeJointSequence(s);
  JointConfig jc;
  jc.keep_history_for_batch = true;
  JointBackend backend(trackerConfigFor(TrackerMethod::kConf), jc);
  const auto out = run(backend, seq);
  const Trajectory smoothed = backend.smoothedTrajectory();
  ASSERT_EQ(smoothed.size(), seq.size());
  double online = 0.0, batch = 0.0, odom = 0.0;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    EXPECT_DOUBLE_EQ(smoothed[k].stamp_s, seq[k].odometry.stamp_s);
    ASSERT_TRUE(isValidPose(smoothed[k].T_world_ego)) << k;
    online += translationError(out[k].T_world_ego, seq[k].T_world_ego_true) / seq.size();
    batch += translationError(smoothed[k].T_world_ego, seq[k].T_world_ego_true) / seq.size();
    odom += translationError(seq[k].odometry.T_world_ego, seq[k].T_world_ego_true) / seq.size();
  }
  // The batch MAP under the tracker's loose motion model stays between odometry and the online
  // fixed lag (whose anchors are held exactly, i.e. over-confident) on these sequences.
  EXPECT_LT(batch, odom * 1.05) << "online " << online;
  EXPECT_GT(std::abs(batch - odom), 1e-3);  // it did move the trajectory
  JointBackend no_history(trackerConfigFor(TrackerMethod::kConf), JointConfig{});
  EXPECT_TRUE(no_history.smoothedTrajectory().empty());
}

}  // namespace
}  // namespace slammot
