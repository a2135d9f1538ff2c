// False positives (count, placement on clutter) and detection scores of the emulator.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include <gtest/gtest.h>

#include "sim/detector/detector_model.hpp"
#include "sim/detector/detector_stats.hpp"
#include "slammot/core/iou.hpp"
#include "synthetic.hpp"

namespace slammot::sim {
namespace {

using test::carAt;
using test::clutterScene;
using test::ClutterScene;
using test::configFor;
using test::emptyFrame;
using test::gtFrame;

int countFrom(const DetectorEmulator& e, int id) {
  return static_cast<int>(std::count(e.lastSourceIds().begin(), e.lastSourceIds().end(), id));
}

TEST(DetectorEmulator, FalsePositiveCountIsPoissonAtTheConfiguredRate) {
  for (double rate : {0.3, 2.0}) {
    DetectorConfig cfg = configFor("second", 21);
    cfg.profile.fp_rate_per_frame = rate;
    DetectorEmulator emu(cfg);
    const int n = 3000;
    double sum = 0.0, sum2 = 0.0;
    for (int f = 0; f < n; ++f) {
      emu.detect(emptyFrame(f), gtFrame(f, {}));
      const double c = static_cast<double>(countFrom(emu, -1));
      sum += c;
      sum2 += c * c;
    }
    const double mean = sum / n;
    const double var = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, rate, 3.0 * std::sqrt(rate / n)) << rate;
    EXPECT_NEAR(var / mean, 1.0, 0.15) << rate;  // Poisson dispersion, not a fixed count
  }
}

struct ClutterSplit {
  int fps = 0, on_wall = 0, in_row = 0;
};

ClutterSplit clutterSplit(double range_exponent) {
  DetectorConfig cfg = configFor("pvrcnn", 4);
  cfg.profile.fp_rate_per_frame = 3.0;
  cfg.profile.fp_clutter_range_exponent = range_exponent;
  DetectorEmulator emu(cfg);
  ClutterSplit c;
  for (int f = 0; f < 300; ++f) {
    const ClutterScene s = clutterScene(f);
    const auto dets = emu.detect(s.frame, s.gt);
    const Box3 parked = test::sensorBox(s.gt, s.gt.objects[0]);
    for (std::size_t i = 0; i < dets.size(); ++i) {
      if (emu.lastSourceIds()[i] != -1) continue;
      const Box3& b = dets[i].box_sensor;
      ++c.fps;
      EXPECT_GE(b.length_m, 2.8);
      EXPECT_LE(b.length_m, 5.5);
      EXPECT_GE(b.width_m, 1.3);
      EXPECT_LE(b.width_m, 2.1);
      EXPECT_NEAR(b.center_m.z() - 0.5 * b.height_m, -1.73, 0.05);  // stands on the ground
      c.on_wall += std::abs(b.center_m.x() - 25.0) < 1.2 && std::abs(b.center_m.y()) < 21.0;
      c.in_row += (b.center_m - parked.center_m).norm() < 6.0 && iou3d(b, parked) == 0.0;
    }
  }
  return c;
}

TEST(DetectorEmulator, FalsePositivesSitMostlyOnClutterWithCarSizes) {
  // The wall's returns (x = 25, |y| <= 20 m, mean r^2 758) and the parked car's (r^2 145) are as
  // many. Picked with weight r^2 (per square metre of clutter) the wall takes 5.2 times the
  // parked row's share; with weight r^0 (per return) they split evenly.
  const ClutterSplit area = clutterSplit(2.0);
  ASSERT_GT(area.fps, 700);
  EXPECT_GT(static_cast<double>(area.on_wall + area.in_row) / area.fps, 0.7);  // configured 0.8
  EXPECT_NEAR(static_cast<double>(area.in_row) / std::max(area.on_wall, 1), 145.4 / 758.0, 0.06);
  EXPECT_GT(area.in_row, 0.08 * area.fps);
  const ClutterSplit per_return = clutterSplit(0.0);
  EXPECT_NEAR(static_cast<double>(per_return.in_row) / std::max(per_return.on_wall, 1), 1.0, 0.2);
}

// Shared stream for the score tests: objects over a spread of ranges, points and occlusion.
struct ScoredStream {
  std::vector<double> tp_conf, tp_iou, fp_conf, tp_raw, fp_raw;
};
ScoredStream scoredStream(const std::string& profile, std::uint64_t seed) {
  DetectorConfig cfg = configFor(profile, seed);
  DetectorEmulator emu(cfg);
  ScoredStream out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> range(5.0, 60.0), vis(0.15, 1.0);
  std::vector<GroundTruthObject> objs;
  for (int i = 0; i < 30; ++i) {
    const double r = range(rng);
    objs.push_back(carAt(i, r, 0.2 * i, static_cast<int>(20000.0 / (r * r) * vis(rng)) + 1,
                         vis(rng), test::testEgoPose()));
  }
  for (int f = 0; f < 150; ++f) {
    const GroundTruthFrame gt = gtFrame(f, objs);
    const auto dets = emu.detect(emptyFrame(f), gt);
    for (std::size_t i = 0; i < dets.size(); ++i) {
      const int src = emu.lastSourceIds()[i];
      if (src < 0) {
        out.fp_conf.push_back(dets[i].confidence);
        out.fp_raw.push_back(dets[i].raw_score);
      } else {
        out.tp_conf.push_back(dets[i].confidence);
        out.tp_raw.push_back(dets[i].raw_score);
        out.tp_iou.push_back(
            iou3d(dets[i].box_sensor, test::sensorBox(gt, objs[static_cast<std::size_t>(src)])));
      }
    }
  }
  return out;
}

TEST(DetectorEmulator, ConfidenceIsInformativeButNotAnOracle) {
  for (const auto& name : detectorProfileNames()) {
    const ScoredStream s = scoredStream(name, 31);
    ASSERT_GT(s.tp_conf.size(), 2000u) << name;
    const double rho = spearmanCorrelation(s.tp_conf, s.tp_iou);
    EXPECT_GT(rho, 0.4) << name;
    EXPECT_LT(rho, 0.95) << name;
    for (double c : s.tp_conf) ASSERT_TRUE(c >= 0.0 && c <= 1.0);
  }
}

TEST(DetectorEmulator, FalsePositiveScoresMostlyBelowTheMedianTruePositive) {
  for (const auto& name : detectorProfileNames()) {
    const ScoredStream s = scoredStream(name, 32);
    ASSERT_GT(s.fp_conf.size(), 150u) << name;
    const double med = median(s.tp_conf);
    const auto below =
        std::count_if(s.fp_conf.begin(), s.fp_conf.end(), [&](double c) { return c < med; });
    // "More often than not", with a margin a score blind to TP/FP (about 0.5) fails.
    EXPECT_GT(static_cast<double>(below) / s.fp_conf.size(), 0.75) << name;
    // The raw scores keep the same order (the mapping is monotone).
    const double med_raw = median(s.tp_raw);
    const auto below_raw =
        std::count_if(s.fp_raw.begin(), s.fp_raw.end(), [&](double r) { return r < med_raw; });
    EXPECT_EQ(below, below_raw) << name;
  }
}

TEST(DetectorEmulator, RawScoresSpanEachDetectorsRange) {
  const ScoredStream pv = scoredStream("pvrcnn", 33);
  const ScoredStream pr = scoredStream("pointrcnn", 33);
  for (double r : pv.tp_raw) ASSERT_TRUE(r >= 0.0 && r <= 1.0);
  for (double r : pv.fp_raw) ASSERT_TRUE(r >= 0.1 - 1e-9 && r <= 1.0);  // OpenPCDet threshold 0.1
  const auto [lo, hi] = std::minmax_element(pr.tp_raw.begin(), pr.tp_raw.end());
  const auto fp_lo = *std::min_element(pr.fp_raw.begin(), pr.fp_raw.end());
  EXPECT_GT(*hi, 10.0);  // unbounded logits, KITTI PointRCNN files reach ~16
  EXPECT_LT(*hi, 25.0);
  EXPECT_LT(std::min(*lo, fp_lo), 0.0);
  EXPECT_GE(std::min(*lo, fp_lo), -0.85 - 1e-9);
}

TEST(DetectorEmulator, ConfidenceIsWhatTheReplaysCalibrationMakesOfTheRawScore) {
  // `slammot kitti` feeds the tracker sigmoid(raw) for logit scores (PointRCNN's files) and the
  // raw score itself for probabilities: the bench must feed the same detector's boxes the same.
  for (const auto& name : detectorProfileNames()) {
    const ScoredStream s = scoredStream(name, 34);
    const bool logits = detectorProfileByName(name).raw_score_kind == RawScoreKind::kLinear;
    ASSERT_EQ(s.tp_conf.size(), s.tp_raw.size());
    for (std::size_t i = 0; i < s.tp_raw.size(); ++i) {
      const double want = logits ? 1.0 / (1.0 + std::exp(-s.tp_raw[i])) : s.tp_raw[i];
      ASSERT_NEAR(s.tp_conf[i], want, 1e-12) << name;
    }
    for (std::size_t i = 0; i < s.fp_raw.size(); ++i) {
      const double want = logits ? 1.0 / (1.0 + std::exp(-s.fp_raw[i])) : s.fp_raw[i];
      ASSERT_NEAR(s.fp_conf[i], want, 1e-12) << name;
    }
  }
}

}  // namespace
}  // namespace slammot::sim
