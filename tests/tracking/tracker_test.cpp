// Tracker behaviour on synthetic streams: occlusion recovery with and without confidence, the
// N = 12 missed-frame rule, confidence decay, one detection per track, moving ego, turning target.

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/tracking/tracker.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

using test::SyntheticTarget;

struct RunResult {
  std::vector<std::vector<int>>
      ids;  ///< Per target, per frame: matched output id (-1 none/occluded).
  std::vector<std::vector<TrackOutput>> outputs;
};

RunResult run(const TrackerConfig& cfg, const std::vector<SyntheticTarget>& targets, int frames,
              const std::function<Eigen::Isometry3d(double)>& ego = nullptr, unsigned seed = 11) {
  Tracker tracker(cfg);
  std::mt19937 rng(seed);
  RunResult r;
  r.ids.assign(targets.size(), std::vector<int>(frames, -1));
  for (int k = 0; k < frames; ++k) {
    const double t = 0.1 * k;
    const Eigen::Isometry3d T = ego ? ego(t) : Eigen::Isometry3d::Identity();
    const auto out = tracker.update(test::detectTargets(targets, k, 0.1, T, rng), T, t);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (targets[i].visible(k)) r.ids[i][k] = test::nearestTrackId(out, targets[i].box_world(t));
    }
    r.outputs.push_back(out);
  }
  return r;
}

std::set<int> idsFrom(const std::vector<int>& ids, int from, int to) {
  std::set<int> s;
  for (int k = from; k < to && k < static_cast<int>(ids.size()); ++k) {
    if (ids[k] >= 0) s.insert(ids[k]);
  }
  return s;
}

/// A on the near lane (y = 8) going +x; B on the far lane (y = 12) going -x, hidden behind A for
/// frames 20..29 while braking from 8 to 5.5 m/s, so the constant-velocity prediction is 1.25 m
/// ahead of it when it reappears.
std::vector<SyntheticTarget> crossingScene() {
  SyntheticTarget a{[](double t) { return test::carBox(-20.0 + 8.0 * t, 8.0, 0.0); }};
  a.confidence = 0.85;
  SyntheticTarget b{[](double t) {
    double x;
    if (t < 2.0) {
      x = 20.0 - 8.0 * t;
    } else if (t < 3.0) {
      x = 4.0 - 8.0 * (t - 2.0) + 1.25 * (t - 2.0) * (t - 2.0);
    } else {
      x = -2.75 - 5.5 * (t - 3.0);
    }
    return test::carBox(x, 12.0, M_PI);
  }};
  b.visible = [](int k) { return k < 20 || k >= 30; };
  b.confidence = 0.8;
  return {a, b};
}

TEST(Tracker, ConfKeepsBothIdentitiesThroughTheOcclusion) {
  const RunResult r = run(trackerConfigFor(TrackerMethod::kConf), crossingScene(), 60);
  EXPECT_EQ(idsFrom(r.ids[0], 3, 60).size(), 1u);
  const auto b_before = idsFrom(r.ids[1], 3, 20);
  const auto b_after = idsFrom(r.ids[1], 30, 60);
  ASSERT_EQ(b_before.size(), 1u);
  EXPECT_EQ(b_after, b_before);
  EXPECT_NE(*idsFrom(r.ids[0], 3, 60).begin(), *b_before.begin());
}

TEST(Tracker, WithoutConfidenceTheReappearingTargetGetsANewIdentity) {
  // fg3dmot: Sigma_j = Gamma and no c_pre, so the 1.25 m prediction error is outside the gate:
  // B's old track coasts and dies, a new one is born (the failure mode of Sec. III-D).
  const RunResult r = run(trackerConfigFor(TrackerMethod::kFg3dmot), crossingScene(), 60);
  EXPECT_EQ(idsFrom(r.ids[0], 3, 60).size(), 1u);  // the unoccluded target is unaffected
  const auto b_before = idsFrom(r.ids[1], 3, 20);
  const auto b_after = idsFrom(r.ids[1], 34, 60);
  ASSERT_EQ(b_before.size(), 1u);
  ASSERT_EQ(b_after.size(), 1u);
  EXPECT_NE(*b_after.begin(), *b_before.begin());
}

/// conf with every coasting frame reported, so the track lifetime is visible in the output.
TrackerConfig confReportingCoasting() {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  cfg.classes.car.max_reported_misses = cfg.classes.car.max_missed_frames;
  return cfg;
}

std::vector<SyntheticTarget> gapScene(int gap_frames) {
  SyntheticTarget a{[](double t) { return test::carBox(-10.0 + 5.0 * t, 10.0, 0.0); }};
  a.visible = [gap_frames](int k) { return k < 20 || k >= 20 + gap_frames; };
  return {a};
}

TEST(Tracker, TwelveMissedFramesKeepTheTrack) {
  const RunResult r = run(confReportingCoasting(), gapScene(12), 45);
  EXPECT_EQ(idsFrom(r.ids[0], 3, 45).size(), 1u);
  ASSERT_EQ(r.outputs[31].size(), 1u);  // 12th missed frame: still reported, predicted only
  EXPECT_FALSE(r.outputs[31][0].updated);
  EXPECT_EQ(r.outputs[31][0].misses, 12);
  EXPECT_TRUE(r.outputs[32][0].updated);
}

TEST(Tracker, ThirteenMissedFramesEndTheTrack) {
  const RunResult r = run(confReportingCoasting(), gapScene(13), 46);
  const auto before = idsFrom(r.ids[0], 3, 20);
  const auto after = idsFrom(r.ids[0], 33, 46);
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_NE(*before.begin(), *after.begin());
  EXPECT_EQ(r.outputs[31].size(), 1u);
  EXPECT_TRUE(r.outputs[32].empty());  // 13th miss: deleted
}

TEST(Tracker, PredictionConfidenceDecaysAsOneMinusAlphaToTheN) {
  const TrackerConfig cfg = confReportingCoasting();
  const RunResult r = run(cfg, gapScene(12), 32);
  ASSERT_EQ(r.outputs[19].size(), 1u);
  const double c_last = r.outputs[19][0].confidence;
  EXPECT_GT(c_last, 0.85);  // pulled from 1 toward c_det = 0.85
  EXPECT_LT(c_last, 1.0);
  for (int n = 1; n <= 12; ++n) {
    ASSERT_EQ(r.outputs[19 + n].size(), 1u);
    EXPECT_NEAR(r.outputs[19 + n][0].confidence, std::pow(1.0 - cfg.confidence.alpha, n) * c_last,
                1e-12);
  }
}

TEST(Tracker, OneDetectionFeedsOneTrack) {
  // Two cars 2.5 m apart; the second is missed for frames 12..14 while the first's detection lies
  // inside its (wide, conf) gate.
  SyntheticTarget a{[](double t) { return test::carBox(5.0 * t, 10.0, 0.0); }};
  SyntheticTarget b{[](double t) { return test::carBox(5.0 * t, 12.5, 0.0); }};
  b.visible = [](int k) { return k < 12 || k >= 15; };
  const RunResult r = run(confReportingCoasting(), {a, b}, 25);
  for (int k = 12; k < 15; ++k) {
    int updated = 0;
    for (const auto& o : r.outputs[k]) updated += o.updated ? 1 : 0;
    EXPECT_EQ(updated, 1) << k;
    EXPECT_EQ(r.outputs[k].size(), 2u);
  }
  EXPECT_EQ(idsFrom(r.ids[0], 3, 25).size(), 1u);
  EXPECT_EQ(idsFrom(r.ids[1], 3, 25), idsFrom(r.ids[1], 15, 25));
}

TEST(Tracker, MovingEgoGivesStableWorldTracks) {
  SyntheticTarget a{[](double t) { return test::carBox(100.0 + 12.0 * t, 53.5, 0.05); }};
  auto ego = [](double t) {
    return poseFromXyzRpy(90.0 + 10.0 * t, 50.0, 1.7, 0.0, 0.01, 0.02 * t);
  };
  const RunResult r = run(trackerConfigFor(TrackerMethod::kConf), {a}, 40, ego);
  EXPECT_EQ(idsFrom(r.ids[0], 3, 40).size(), 1u);
  ASSERT_EQ(r.outputs[39].size(), 1u);
  const TrackOutput& o = r.outputs[39][0];
  EXPECT_LT((o.box_world.center_m - a.box_world(3.9).center_m).head<2>().norm(), 0.3);
  EXPECT_NEAR(o.speed_mps, 12.0, 0.5);
}

TEST(Tracker, TurningTargetIsFollowedWithItsTurnRate) {
  // v = 8 m/s, omega = 0.3 rad/s (radius 26.7 m), starting at (0, 10) heading +x.
  SyntheticTarget a{[](double t) {
    const double r = 8.0 / 0.3;
    const double th = 0.3 * t;
    return test::carBox(r * std::sin(th), 10.0 + r * (1.0 - std::cos(th)), th);
  }};
  const RunResult r = run(trackerConfigFor(TrackerMethod::kConf), {a}, 60);
  EXPECT_EQ(idsFrom(r.ids[0], 3, 60).size(), 1u);
  ASSERT_EQ(r.outputs[59].size(), 1u);
  EXPECT_NEAR(r.outputs[59][0].speed_mps, 8.0, 0.5);
  EXPECT_NEAR(r.outputs[59][0].yaw_rate_radps, 0.3, 0.1);
}

TEST(Tracker, BirthNeedsConfidentConsecutiveDetections) {
  const TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  SyntheticTarget a{[](double t) { return test::carBox(5.0 * t, 10.0, 0.0); }};
  SyntheticTarget low{[](double t) { return test::carBox(5.0 * t, -10.0, 0.0); }};
  low.confidence = 0.3;  // above the discard score, below the birth score
  const RunResult r = run(cfg, {a, low}, 10);
  for (int k = 0; k < cfg.classes.car.confirm_hits - 1; ++k) EXPECT_TRUE(r.outputs[k].empty()) << k;
  for (int k = cfg.classes.car.confirm_hits - 1; k < 10; ++k)
    EXPECT_EQ(r.outputs[k].size(), 1u) << k;
  EXPECT_EQ(r.ids[1][9], -1);
}

TEST(Tracker, RejectsInvalidInput) {
  for (auto m : {TrackerMethod::kConf, TrackerMethod::kAb3dmot}) {
    Tracker tracker(trackerConfigFor(m));
    Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
    bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(tracker.update({}, bad, 0.0), std::invalid_argument);
    EXPECT_NO_THROW(tracker.update({}, Eigen::Isometry3d::Identity(), 0.0));
    EXPECT_THROW(tracker.update({}, Eigen::Isometry3d::Identity(), 0.0), std::invalid_argument);
  }
}

}  // namespace
}  // namespace slammot
