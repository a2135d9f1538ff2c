// Association gate on the track's covariance (Eq. 7', prediction_gate.hpp) and the KITTI score.

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/prediction_gate.hpp"
#include "slammot/tracking/tracker.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

/// A confirmed car track at (20, 0) heading +x at 10 m/s, predicted to stamp 1.0 s, last
/// updated at `last_update_s`, with P_post = Gamma-sized.
Track trackAt(double last_update_s, double c_hat = 1.0) {
  Track t;
  t.id = 1;
  t.size_m = {4.5, 1.8, 1.6};
  t.c_hat = t.c_pre = c_hat;
  t.velocity_initialised = true;
  t.last_update_stamp_s = last_update_s;
  t.P_post_world = Eigen::Vector4d(0.04, 0.04, 0.04, 0.04).asDiagonal();
  t.nodes.push_back({10, 1.0, {20.0, 0.0, 0.8, 0.0}, {10.0, 0.0}, -1});
  return t;
}

Detection detectionAt(double x, double y, double c_det) {
  Detection d;
  d.box_sensor = test::carBox(x, y, 0.0);
  d.confidence = c_det;
  d.raw_score = 2.0 * c_det;
  return d;
}

TEST(PredictionCovariance, GrowsWithTheCoastAlongTheHeadingAndIsCapped) {
  const CtrvNoiseConfig q;
  EXPECT_NEAR(ctrvPredictionCovariance(q, 0.0, 10.0, 0.0, {0.5, 0.5}).norm(), 0.0, 1e-15);
  const Eigen::Matrix4d p1 = ctrvPredictionCovariance(q, 0.1, 10.0, 0.0, {10.0, 10.0});
  const Eigen::Matrix4d p5 = ctrvPredictionCovariance(q, 0.5, 10.0, 0.0, {10.0, 10.0});
  EXPECT_GT(p5(0, 0), 2.0 * p1(0, 0));  // the speed random walk integrates: faster than tau
  EXPECT_GT(p5(3, 3), p1(3, 3));
  // Heading +y: the along-track variance moves from x to y.
  const Eigen::Matrix4d py = ctrvPredictionCovariance(q, 0.5, 10.0, M_PI / 2.0, {10.0, 10.0});
  EXPECT_NEAR(py(1, 1), p5(0, 0), 1e-12);
  EXPECT_NEAR(py(0, 0), p5(1, 1), 1e-12);
  const Eigen::Matrix4d capped = ctrvPredictionCovariance(q, 1.2, 20.0, 0.3, {0.5, 0.5});
  const Eigen::Matrix2d xy = capped.topLeftCorner<2, 2>();
  EXPECT_LE(xy.eigenvalues().real().maxCoeff(), 0.25 + 1e-12);
}

TEST(PredictionGate, GrowsWithTheFramesSinceTheLastUpdate) {
  const TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  const EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  const Detection d = detectionAt(20.0, 1.4, 0.95);  // 1.4 m across the predicted track
  const double fresh = predictionGateCost(cfg, trackAt(0.9), d, ego.data());
  const double coasted = predictionGateCost(cfg, trackAt(0.2), d, ego.data());
  EXPECT_GT(fresh, cfg.gate.prediction_gate_chi2);    // one frame after an update: a neighbour
  EXPECT_LT(coasted, cfg.gate.prediction_gate_chi2);  // after 8 missed frames: within reach
}

TEST(PredictionGate, DoubtedDetectionsDoNotWidenIt) {
  // Eq. 7 with Sigma_j = Gamma (1 - c) beta admits a c = 0.2 detection 3 m away (Sigma_j = 64
  // Gamma); Eq. 7' gates every detection on the track's covariance, the doubted one harder.
  const TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  const EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  const Track t = trackAt(0.9);
  const Detection clutter = detectionAt(23.0, 0.0, 0.2);
  EXPECT_GT(predictionGateCost(cfg, t, clutter, ego.data()), cfg.gate.prediction_gate_chi2);
  const Detection near_doubted = detectionAt(20.2, 0.1, 0.2);
  const Detection near_sure = detectionAt(20.2, 0.1, 0.9);
  EXPECT_GT(predictionGateCost(cfg, t, near_doubted, ego.data()),
            predictionGateCost(cfg, t, near_sure, ego.data()));
  EXPECT_LT(predictionGateCost(cfg, t, near_doubted, ego.data()), cfg.gate.prediction_gate_chi2);
}

TEST(PredictionGate, FusionKeepsATrackFedWithDoubtedDetectionsUncertain) {
  const Eigen::Matrix4d prior = Eigen::Matrix4d::Identity() * 0.2;
  EXPECT_NEAR((fusedCovariance(prior, prior) - prior / 2.0).norm(), 0.0, 1e-12);
  const Eigen::Matrix4d wide = Eigen::Matrix4d::Identity() * 200.0;
  EXPECT_NEAR(fusedCovariance(prior, wide)(0, 0), 0.2, 1e-3);
}

/// One target seen for 20 frames, then gone; from frame 20 a low-confidence false detection
/// 3.5 m ahead of where the target would be, every other frame.
std::vector<Detection> ghostStream(int k, std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Detection> out;
  const double x = -10.0 + 8.0 * 0.1 * k;
  if (k < 20) out.push_back(detectionAt(x + 0.05 * n01(rng), 10.0 + 0.05 * n01(rng), 0.9));
  if (k >= 20 && k % 2 == 0) out.push_back(detectionAt(x + 3.5, 10.3, 0.2));
  return out;
}

int reportedFramesAfterTheTargetLeft(const TrackerConfig& cfg) {
  Tracker tracker(cfg);
  std::mt19937 rng(5);
  int reported = 0;
  for (int k = 0; k < 60; ++k) {
    const auto out = tracker.update(ghostStream(k, rng), Eigen::Isometry3d::Identity(), 0.1 * k);
    if (k >= 20 + cfg.classes.car.max_reported_misses + 1 && !out.empty()) ++reported;
  }
  return reported;
}

TEST(PredictionGate, LowConfidenceClutterDoesNotKeepALostTrackAlive) {
  TrackerConfig eq7 = trackerConfigFor(TrackerMethod::kConf);
  eq7.gate.gate_with_prediction_covariance = false;
  EXPECT_GT(reportedFramesAfterTheTargetLeft(eq7), 10);  // the ghost the Eq. 7 gate feeds
  EXPECT_EQ(reportedFramesAfterTheTargetLeft(trackerConfigFor(TrackerMethod::kConf)), 0);
}

TEST(TrackScore, IsARawScoreNotTheSaturatedConfidence) {
  // c_det = sigmoid(logit) saturates near 1; the KITTI score keeps the detector's own ranking
  // (rising scores: the last one is above the mean, trackScore).
  for (auto m : {TrackerMethod::kConf, TrackerMethod::kAb3dmot}) {
    Tracker tracker(trackerConfigFor(m));
    std::vector<TrackOutput> out;
    for (int k = 0; k < 6; ++k) {
      Detection d = detectionAt(5.0 + 0.5 * k, 10.0, 0.9999);
      d.raw_score = 9.0 + k;
      out = tracker.update({d}, Eigen::Isometry3d::Identity(), 0.1 * k);
    }
    ASSERT_EQ(out.size(), 1u) << toString(m);
    EXPECT_DOUBLE_EQ(out[0].score, 14.0) << toString(m);
  }
}

// The spatial pre-gate (predictionGateScale) must never drop a detection Eq. 7' would admit.
TEST(PredictionGate, SpatialReachContainsEveryAdmittedDetection) {
  const TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  const EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int admitted = 0, rejected_far = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Track t = trackAt(1.0 - 0.1 * (trial % 12), 0.5 + 0.5 * std::abs(u(rng)));
    const double reach_scale = predictionGateScale(cfg, t);
    const double trace_p = trackPriorCovariance(cfg, t).trace();
    const Detection d =
        detectionAt(20.0 + 6.0 * u(rng), 6.0 * u(rng), 0.05 + 0.9 * std::abs(u(rng)));
    const double dist2 = (d.box_sensor.center_m - Eigen::Vector3d(20.0, 0.0, 0.8)).squaredNorm();
    const double reach2 = reach_scale * (trace_p + detectorNoiseTrace(cfg, d.cls));
    if (predictionGateCost(cfg, t, d, ego.data()) < cfg.gate.prediction_gate_chi2) {
      ++admitted;
      EXPECT_LE(dist2, reach2) << "trial " << trial;
    } else if (dist2 > reach2) {
      ++rejected_far;
    }
  }
  EXPECT_GT(admitted, 100);  // the test reaches the gate's edge from both sides
  EXPECT_GT(rejected_far, 100);
}

}  // namespace
}  // namespace slammot
