#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sim/detector/detector_model.hpp"
#include "sim/detector/detector_profile.hpp"

namespace slammot::sim {
namespace {

TEST(DetectorModel, ProbabilityZeroWithoutPointsAndBeyondRange) {
  for (const auto& name : detectorProfileNames()) {
    const DetectorProfile p = detectorProfileByName(name);
    EXPECT_EQ(detectionProbability(p, 0, 1.0, 10.0), 0.0) << name;
    EXPECT_EQ(detectionProbability(p, -3, 1.0, 10.0), 0.0) << name;
    EXPECT_EQ(detectionProbability(p, 500, 1.0, p.max_range_m + 1.0), 0.0) << name;
  }
}

TEST(DetectorModel, ProbabilityRisesWithPointsAndSaturatesAtBestRecall) {
  for (const auto& name : detectorProfileNames()) {
    const DetectorProfile p = detectorProfileByName(name);
    double prev = 0.0;
    for (int n : {1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 1000}) {
      const double q = detectionProbability(p, n, 1.0, 20.0);
      EXPECT_GT(q, prev) << name << " n=" << n;
      prev = q;
    }
    EXPECT_NEAR(detectionProbability(p, static_cast<int>(p.points_at_half_recall), 1.0, 20.0),
                0.5 * p.recall_max, 1e-9);
    EXPECT_LE(prev, p.recall_max);
    EXPECT_GT(prev, 0.99 * p.recall_max) << name;  // saturated at 1000 points
    EXPECT_LT(detectionProbability(p, 1, 1.0, 20.0), 0.25 * p.recall_max) << name;
  }
}

TEST(DetectorModel, ProbabilityFallsWithOcclusion) {
  const DetectorProfile p = detectorProfileByName("pvrcnn");
  EXPECT_LT(detectionProbability(p, 50, 0.2, 20.0), detectionProbability(p, 50, 0.6, 20.0));
  EXPECT_LT(detectionProbability(p, 50, 0.6, 20.0), detectionProbability(p, 50, 1.0, 20.0));
}

TEST(DetectorModel, SigmasGrowWithRangeAndOcclusionAlongExceedsAcross) {
  for (const auto& name : detectorProfileNames()) {
    const DetectorProfile p = detectorProfileByName(name);
    const CenterSigmas near = centerSigmas(p, 10.0, 1.0);
    const CenterSigmas far = centerSigmas(p, 50.0, 1.0);
    const CenterSigmas hidden = centerSigmas(p, 10.0, 0.2);
    EXPECT_GT(far.along_m, near.along_m);
    EXPECT_GT(far.across_m, near.across_m);
    // pointrcnn's sigmas are fitted over every car, occluded ones too (no occlusion gain).
    if (p.occlusion_sigma_gain > 0.0) {
      EXPECT_GT(hidden.across_m, near.across_m) << name;
    }
    EXPECT_GT(near.along_m, near.across_m) << name;
    EXPECT_GT(far.along_m, 1.5 * far.across_m) << name;
    const SizeSigmas s = sizeSigmas(p, 20.0, 1.0, 3.88, 1.63, 1.53);
    EXPECT_GT(s.length_m, s.width_m) << name;
    EXPECT_GT(s.length_m, s.height_m) << name;
    EXPECT_GE(yawSigma(p, 50.0, 1.0), yawSigma(p, 10.0, 1.0)) << name;
  }
}

TEST(DetectorModel, OnOffMarkovHasTheRequestedStationaryShareAndRunLength) {
  const OnOffMarkov m = onOffMarkov(0.1, 4.0);
  EXPECT_NEAR(m.p_off_to_on, 0.25, 1e-12);
  EXPECT_NEAR(m.p_on_to_off / (m.p_on_to_off + m.p_off_to_on), 0.1, 1e-12);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u01;
  bool off = false;
  int off_frames = 0, runs = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const bool was = off;
    off = off ? !(u01(rng) < m.p_off_to_on) : (u01(rng) < m.p_on_to_off);
    off_frames += off;
    runs += (off && !was);
  }
  EXPECT_NEAR(static_cast<double>(off_frames) / n, 0.1, 0.01);
  EXPECT_NEAR(static_cast<double>(off_frames) / runs, 4.0, 0.2);
}

TEST(DetectorModel, RawScoreRoundTripsToConfidence) {
  for (const auto& name : detectorProfileNames()) {
    const DetectorProfile p = detectorProfileByName(name);
    for (double s : {-4.0, -1.0, 0.0, 0.7, 3.0, 6.0}) {
      const double raw = rawScoreFromLatent(p, s);
      EXPECT_NEAR(confidenceFromRawScore(p, raw), logistic(s), 1e-9) << name << " s=" << s;
      if (p.raw_score_kind == RawScoreKind::kSigmoid) {
        EXPECT_GE(raw, 0.0);
        EXPECT_LE(raw, 1.0);
      }
    }
    EXPECT_LT(rawScoreFromLatent(p, -1.0), rawScoreFromLatent(p, 1.0));
  }
  // PointRCNN: unbounded logits, the AB3DMOT operating point 3.24 at confidence 0.5.
  const DetectorProfile pr = detectorProfileByName("pointrcnn");
  EXPECT_NEAR(rawScoreFromLatent(pr, 0.0), 3.240738, 1e-9);
  EXPECT_GT(rawScoreFromLatent(pr, 5.0), 10.0);
  EXPECT_LT(rawScoreFromLatent(pr, pr.score_floor), 0.0);
}

TEST(DetectorModel, MixSeedSeparatesNeighbouringIds) {
  EXPECT_NE(mixSeed(1), mixSeed(2));
  EXPECT_NE(mixSeed(0), 0u);
}

}  // namespace
}  // namespace slammot::sim
