// Regression tests of the roundabout failure (MOTA 0.24 vs 0.83 for ab3dmot): a car that turns
// into a tight curve must keep its track and identity, and coasting tracks are not reported as
// boxes for the whole N = 12 frame prediction horizon.

#include <cmath>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "slammot/core/angles.hpp"
#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/tracker.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

using test::SyntheticTarget;

/// Straight at 8 m/s along +x for 2 s, then a left turn at 0.8 rad/s (radius 10 m), as a car
/// entering a roundabout: the yaw rate jumps from 0 to 0.8 rad/s within one frame.
Box3 roundaboutEntry(double t) {
  if (t < 2.0) return test::carBox(-16.0 + 8.0 * t, 10.0, 0.0);
  const double radius = 10.0;
  const double th = 0.8 * (t - 2.0);
  return test::carBox(radius * std::sin(th), 10.0 + radius * (1.0 - std::cos(th)), th);
}

class CurvedMotion : public ::testing::TestWithParam<TrackerMethod> {};

TEST_P(CurvedMotion, TurningIntoARoundaboutKeepsTrackAndIdentity) {
  SyntheticTarget a{roundaboutEntry};
  a.confidence = 0.93;  // the emulated PointRCNN's median true-positive confidence
  Tracker tracker(trackerConfigFor(GetParam()));
  std::mt19937 rng(5);
  std::set<int> ids;
  const int frames = 50;  // 2 s straight, 3 s turning (2.4 rad of heading change)
  for (int k = 0; k < frames; ++k) {
    const double t = 0.1 * k;
    const auto out =
        tracker.update(test::detectTargets({a}, k, 0.1, Eigen::Isometry3d::Identity(), rng),
                       Eigen::Isometry3d::Identity(), t);
    if (k < 3) continue;  // confirmation
    ASSERT_EQ(out.size(), 1u) << "frame " << k;
    EXPECT_TRUE(out[0].updated) << "frame " << k << ": the detection left the gate";
    ids.insert(out[0].id);
    const Box3 truth = roundaboutEntry(t);
    // conf weighs a c = 0.93 detection at Sigma_j = 5.6 Gamma (beta = 80): its box lags ~0.5 m
    // at the step of the turn rate (0.50 m at frame 29 with the speed random walk of 4
    // m/s/sqrt(s)).
    EXPECT_LT((out[0].box_world.center_m - truth.center_m).head<2>().norm(), 0.6) << "frame " << k;
    // The yaw rate steps from 0 to 0.8 rad/s within a frame; the estimate may lag a little.
    EXPECT_LT(std::abs(angleDiff(out[0].box_world.yaw_rad, truth.yaw_rad)), 0.25) << "frame " << k;
  }
  EXPECT_EQ(ids.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(FactorGraphMethods, CurvedMotion,
                         ::testing::Values(TrackerMethod::kConf, TrackerMethod::kConfPred,
                                           TrackerMethod::kFg3dmot),
                         [](const ::testing::TestParamInfo<TrackerMethod>& p) {
                           std::string name(toString(p.param));
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

TEST(TrackReporting, CoastingTrackIsReportedOnlyForItsFirstMissesAndKeepsItsIdentity) {
  for (const TrackerMethod m : {TrackerMethod::kConf, TrackerMethod::kAb3dmot}) {
    const TrackerConfig cfg = trackerConfigFor(m);
    SyntheticTarget a{[](double t) { return test::carBox(-10.0 + 5.0 * t, 10.0, 0.0); }};
    a.visible = [](int k) { return k < 20 || k >= 26; };  // 6 missed frames
    Tracker tracker(cfg);
    std::mt19937 rng(3);
    int id_before = -1;
    for (int k = 0; k < 30; ++k) {
      const double t = 0.1 * k;
      const auto out =
          tracker.update(test::detectTargets({a}, k, 0.1, Eigen::Isometry3d::Identity(), rng),
                         Eigen::Isometry3d::Identity(), t);
      if (k == 19) {
        ASSERT_EQ(out.size(), 1u);
        id_before = out[0].id;
      }
      if (k >= 20 && k < 26) {
        const int misses = k - 19;
        const bool reported = misses <= cfg.classes.car.max_reported_misses;
        ASSERT_EQ(out.size(), reported ? 1u : 0u) << toString(m) << " frame " << k;
        if (reported) {
          EXPECT_FALSE(out[0].updated);
        }
      }
      if (k >= 26 && m != TrackerMethod::kAb3dmot) {  // ab3dmot's track died after max_age
        ASSERT_EQ(out.size(), 1u) << "frame " << k;
        EXPECT_EQ(out[0].id, id_before) << "frame " << k;
        EXPECT_TRUE(out[0].updated);
      }
    }
  }
}

TEST(TrackReporting, IsReportedFollowsMaxReportedMisses) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  cfg.classes.car.max_reported_misses = 2;
  TrackOutput o;
  o.mean_confidence = 0.9;
  o.misses = 2;
  EXPECT_TRUE(isReported(cfg, o));
  o.misses = 3;
  EXPECT_FALSE(isReported(cfg, o));
  EXPECT_EQ(trackerConfigFor(TrackerMethod::kAb3dmot).classes.car.max_reported_misses,
            trackerConfigFor(TrackerMethod::kAb3dmot).ab3dmot.max_age_frames - 1);
}

// A persistent false positive (middling scores) is kept but not reported; methods without the
// detection confidence report by the hit rules alone.
TEST(TrackReporting, ConfReportsOnlyTracksWhoseMeanConfidenceReachesTheClassThreshold) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  cfg.classes.pedestrian.report_min_mean_confidence = 0.8;
  TrackOutput o;
  o.cls = ObjectClass::kPedestrian;
  o.mean_confidence = 0.79;
  EXPECT_FALSE(isReported(cfg, o));
  o.mean_confidence = 0.8;
  EXPECT_TRUE(isReported(cfg, o));
  o.cls = ObjectClass::kCar;
  o.mean_confidence = 0.5;
  EXPECT_EQ(isReported(cfg, o), 0.5 >= cfg.classes.car.report_min_mean_confidence);
  for (TrackerMethod m :
       {TrackerMethod::kConfPred, TrackerMethod::kFg3dmot, TrackerMethod::kAb3dmot})
    EXPECT_TRUE(isReported(trackerConfigFor(m), o));
}

TEST(TrackScore, MeanOfTheHitsOrTheLastHitWhicheverIsLargerLessTheMisses) {
  Track t;
  t.hits = 4;
  t.raw_score_sum = 8.0;
  t.last_det_raw_score = 1.0;
  EXPECT_DOUBLE_EQ(trackScore(t, 1.0), 2.0);  // one weak frame does not sink a strong track
  t.last_det_raw_score = 5.0;
  EXPECT_DOUBLE_EQ(trackScore(t, 1.0), 5.0);
  t.misses = 2;  // coasting: each miss costs drop_per_miss
  EXPECT_DOUBLE_EQ(trackScore(t, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(trackScore(t, 0.0), 5.0);
}

TEST(UnknownEgoMotion, WidensEveryClassModelToTheFloorsAndKeepsWiderValues) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  cfg.classes.cyclist.prediction_gate_max_sigma_m = 3.0;
  const TrackerConfig w = withUnknownEgoMotion(cfg);
  for (const ClassModel* m : {&w.classes.car, &w.classes.pedestrian, &w.classes.cyclist}) {
    EXPECT_GE(m->process_noise.sigma_xy_m_per_sqrt_s, cfg.unknown_ego.sigma_xy_m_per_sqrt_s);
    EXPECT_GE(m->prediction_gate_max_sigma_m, cfg.unknown_ego.gate_max_sigma_m);
    EXPECT_GE(m->prediction_gate_accel_across_mps2, cfg.unknown_ego.gate_accel_across_mps2);
  }
  EXPECT_DOUBLE_EQ(w.classes.cyclist.prediction_gate_max_sigma_m, 3.0);
  EXPECT_DOUBLE_EQ(w.classes.car.prediction_gate_accel_along_mps2,
                   cfg.classes.car.prediction_gate_accel_along_mps2);  // untouched
}

// A report threshold set for every method (`--set tracker.report_min_mean_confidence=...`) must
// filter ab3dmot's tracks by their detections' confidence, not hide them all.
TEST(TrackReporting, Ab3dmotTracksCarryTheirMeanConfidence) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kAb3dmot);
  cfg.classes.car.report_min_mean_confidence = 0.8;
  for (const double c_det : {0.9, 0.6}) {
    Tracker tracker(cfg);
    std::vector<TrackOutput> out;
    for (int k = 0; k < 8; ++k) {
      Detection d;
      d.box_sensor = test::carBox(5.0 + 0.5 * k, 10.0, 0.0);
      d.confidence = c_det;
      out = tracker.update({d}, Eigen::Isometry3d::Identity(), 0.1 * k);
    }
    ASSERT_EQ(out.size(), 1u) << c_det;
    EXPECT_DOUBLE_EQ(out[0].mean_confidence, c_det);
    EXPECT_EQ(isReported(cfg, out[0]), c_det >= 0.8);
  }
}

}  // namespace
}  // namespace slammot
