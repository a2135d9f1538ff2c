// Detection probability, misses, forced gaps and determinism (false positives and scores:
// detector_false_positive_test.cpp).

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

TEST(DetectorEmulator, ObjectsWithoutPointsAreNeverDetected) {
  DetectorConfig cfg = configFor("pvrcnn", 3);
  cfg.profile.duplicate_rate = 0.5;
  cfg.profile.fp_rate_per_frame = 0.0;
  DetectorEmulator emu(cfg);
  const Eigen::Isometry3d T = test::testEgoPose();
  for (int f = 0; f < 200; ++f) {
    std::vector<GroundTruthObject> objs;
    for (int i = 0; i < 20; ++i) objs.push_back(carAt(i, 5.0 + 2.0 * i, 0.3 * i, 0, 1.0, T));
    EXPECT_TRUE(emu.detect(emptyFrame(f), gtFrame(f, objs)).empty());
  }
}

// Many independent objects (fresh ids) per points bin: the measured recall must follow the
// profile's curve bin by bin (within 4 standard errors) and rise with points.
TEST(DetectorEmulator, RecallRisesWithPointsAndMatchesTheCurvePerBin) {
  const std::vector<std::pair<int, int>> bins = {{1, 2},   {3, 5},    {6, 10},    {11, 20},
                                                 {21, 50}, {51, 200}, {201, 2000}};
  for (const auto& name : detectorProfileNames()) {
    DetectorConfig cfg = configFor(name, 11);
    cfg.profile.fp_rate_per_frame = 0.0;
    DetectorEmulator emu(cfg);
    std::mt19937_64 rng(5);
    std::vector<double> measured, expected, se;
    int id = 0;
    for (const auto& [lo, hi] : bins) {
      std::uniform_int_distribution<int> pts(lo, hi);
      std::uniform_real_distribution<double> vis(0.3, 1.0);
      double hits = 0.0, p_sum = 0.0;
      const int n = 2000;
      for (int k = 0; k < n; k += 25) {
        std::vector<GroundTruthObject> objs;
        for (int j = 0; j < 25; ++j) {
          objs.push_back(carAt(id++, 8.0 + j, 0.25 * j, pts(rng), vis(rng), test::testEgoPose()));
          p_sum += detectionProbability(cfg.profile, objs.back().points_on_object,
                                        objs.back().visible_fraction, 8.0 + j);
        }
        emu.detect(emptyFrame(0), gtFrame(0, objs));
        hits += static_cast<double>(emu.lastSourceIds().size());
      }
      const double p_model = p_sum / n * (1.0 - cfg.random_miss_rate);
      measured.push_back(hits / n);
      expected.push_back(p_model);
      se.push_back(std::sqrt(std::max(p_model * (1.0 - p_model), 1e-4) / n));
    }
    for (std::size_t b = 0; b < bins.size(); ++b) {
      EXPECT_NEAR(measured[b], expected[b], 4.0 * se[b] + 0.005) << name << " bin " << b;
      if (b > 0) {
        EXPECT_GT(measured[b], measured[b - 1] - 2.0 * se[b]) << name << " bin " << b;
      }
    }
    EXPECT_LT(measured.front(), 0.3) << name;
    EXPECT_GT(measured.back(), 0.8) << name;
    EXPECT_GT(measured[3], measured[0] + 0.3) << name;  // steep through 5-20 points
  }
}

TEST(DetectorEmulator, RecallFallsWithOcclusionAtEqualPoints) {
  DetectorConfig cfg = configFor("pvrcnn", 2);  // an occlusion term on top of the points
  cfg.profile.fp_rate_per_frame = 0.0;
  DetectorEmulator emu(cfg);
  int id = 0, seen_open = 0, seen_hidden = 0;
  for (int f = 0; f < 100; ++f) {
    std::vector<GroundTruthObject> objs;
    for (int j = 0; j < 20; ++j)
      objs.push_back(carAt(id++, 20.0, 0.3 * j, 40, 1.0, test::testEgoPose()));
    for (int j = 0; j < 20; ++j)
      objs.push_back(carAt(id++, 20.0, 0.3 * j + 0.1, 40, 0.1, test::testEgoPose()));
    emu.detect(emptyFrame(0), gtFrame(0, objs));
    for (int s : emu.lastSourceIds()) (s % 40 < 20 ? seen_open : seen_hidden)++;
  }
  EXPECT_GT(seen_open, seen_hidden + 200);  // 2000 draws each; expected gap ~ 0.2 * 2000
}

TEST(DetectorEmulator, RandomMissesComeInRunsAtTheConfiguredRate) {
  DetectorConfig cfg = configFor("pvrcnn", 8);
  cfg.profile.fp_rate_per_frame = 0.0;
  cfg.profile.recall_max = 1.0;  // only the Markov process misses
  cfg.random_miss_rate = 0.1;
  cfg.random_miss_mean_run_frames = 4.0;
  DetectorEmulator emu(cfg);
  const int n_obj = 20, n_frames = 1000;
  std::vector<bool> prev(n_obj, false);
  int misses = 0, runs = 0;
  for (int f = 0; f < n_frames; ++f) {
    std::vector<GroundTruthObject> objs;
    for (int i = 0; i < n_obj; ++i)
      objs.push_back(carAt(i, 15.0, 0.3 * i, 100000, 1.0, test::testEgoPose()));
    emu.detect(emptyFrame(f), gtFrame(f, objs));
    for (int i = 0; i < n_obj; ++i) {
      const bool missed = countFrom(emu, i) == 0;
      misses += missed;
      runs += missed && !prev[static_cast<std::size_t>(i)];
      prev[static_cast<std::size_t>(i)] = missed;
    }
  }
  EXPECT_NEAR(static_cast<double>(misses) / (n_obj * n_frames), 0.1, 0.02);
  EXPECT_NEAR(static_cast<double>(misses) / runs, 4.0, 0.6);  // independent misses would give ~1.1
}

TEST(DetectorEmulator, ForcedGapOfKFramesGivesExactlyKMisses) {
  for (int k : {1, 3, 7}) {
    for (int gap_id : {4, -1}) {
      DetectorConfig base = configFor("pointrcnn", 77);
      DetectorConfig gapped = base;
      gapped.forced_gaps.push_back({gap_id, 20, k});
      DetectorEmulator a(base), b(gapped);
      for (int f = 0; f < 60; ++f) {
        std::vector<GroundTruthObject> objs;
        for (int i = 0; i < 8; ++i)
          objs.push_back(carAt(i, 10.0 + 4.0 * i, 0.4 * i, 30 + 20 * i, 0.7, test::testEgoPose()));
        const auto da = a.detect(emptyFrame(f), gtFrame(f, objs));
        const auto db = b.detect(emptyFrame(f), gtFrame(f, objs));
        const bool in_gap = f >= 20 && f < 20 + k;
        for (int i = 0; i < 8; ++i) {
          const bool hit = gap_id == -1 || gap_id == i;
          const int diff = countFrom(a, i) - countFrom(b, i);
          if (in_gap && hit) {
            EXPECT_EQ(countFrom(b, i), 0) << "k=" << k << " f=" << f;
          } else {
            EXPECT_EQ(diff, 0) << "gap must not change anything else, k=" << k << " f=" << f;
          }
        }
        if (!in_gap) {
          ASSERT_EQ(da.size(), db.size());
          for (std::size_t j = 0; j < da.size(); ++j) EXPECT_EQ(da[j].raw_score, db[j].raw_score);
        }
      }
    }
  }
  // A detectable object (recall 1, no random misses) misses exactly the k gap frames.
  for (int k : {1, 4, 10}) {
    DetectorConfig cfg = configFor("pvrcnn", 5);
    cfg.profile.recall_max = 1.0;
    cfg.random_miss_rate = 0.0;
    cfg.forced_gaps.push_back({2, 30, k});
    DetectorEmulator emu(cfg);
    int misses = 0;
    for (int f = 0; f < 80; ++f) {
      emu.detect(emptyFrame(f),
                 gtFrame(f, {carAt(2, 15.0, 0.1, 100000, 1.0, test::testEgoPose())}));
      misses += countFrom(emu, 2) == 0;
    }
    EXPECT_EQ(misses, k);
  }
  // Repeated: gaps at 30 and 55 within 80 frames.
  DetectorConfig cfg = configFor("pvrcnn", 6);
  cfg.profile.recall_max = 1.0;
  cfg.random_miss_rate = 0.0;
  cfg.forced_gaps.push_back({-1, 30, 6, 25});
  DetectorEmulator emu(cfg);
  int misses = 0;
  for (int f = 0; f < 80; ++f) {
    emu.detect(emptyFrame(f), gtFrame(f, {carAt(9, 15.0, 0.1, 100000, 1.0, test::testEgoPose())}));
    misses += countFrom(emu, 9) == 0;
  }
  EXPECT_EQ(misses, 12);
}

bool sameDetections(const std::vector<Detection>& a, const std::vector<Detection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Box3 &x = a[i].box_sensor, &y = b[i].box_sensor;
    const double vx[] = {x.center_m.x(), x.center_m.y(), x.center_m.z(),  x.length_m,    x.width_m,
                         x.height_m,     x.yaw_rad,      a[i].confidence, a[i].raw_score};
    const double vy[] = {y.center_m.x(), y.center_m.y(), y.center_m.z(),  y.length_m,    y.width_m,
                         y.height_m,     y.yaw_rad,      b[i].confidence, b[i].raw_score};
    if (std::memcmp(vx, vy, sizeof(vx)) != 0 || a[i].cls != b[i].cls) return false;
  }
  return true;
}

TEST(DetectorEmulator, SameSeedSameDetectionsBitForBit) {
  const ClutterScene scene = clutterScene(0);
  auto run = [&](std::uint64_t seed, bool reversed) {
    DetectorEmulator emu(configFor("pointrcnn", seed));
    std::map<int, std::vector<Detection>> per_object;
    std::vector<std::vector<Detection>> all;
    for (int f = 0; f < 40; ++f) {
      ClutterScene s = scene;
      s.gt.index = f;
      for (int i = 0; i < 10; ++i)
        s.gt.objects.push_back(carAt(i, 8.0 + 3.0 * i + 0.1 * f, 0.5 * i, 15 + 30 * i,
                                     0.4 + 0.05 * i, s.gt.T_world_ego));
      if (reversed) std::reverse(s.gt.objects.begin(), s.gt.objects.end());
      all.push_back(emu.detect(s.frame, s.gt));
      for (std::size_t j = 0; j < all.back().size(); ++j) {
        if (emu.lastSourceIds()[j] >= 0)
          per_object[emu.lastSourceIds()[j]].push_back(all.back()[j]);
      }
    }
    return std::make_pair(all, per_object);
  };
  const auto a = run(9, false), b = run(9, false), c = run(10, false), r = run(9, true);
  ASSERT_EQ(a.first.size(), b.first.size());
  for (std::size_t f = 0; f < a.first.size(); ++f)
    EXPECT_TRUE(sameDetections(a.first[f], b.first[f])) << f;
  bool any_diff = false;
  for (std::size_t f = 0; f < a.first.size(); ++f)
    any_diff |= !sameDetections(a.first[f], c.first[f]);
  EXPECT_TRUE(any_diff);
  // Object order does not matter: each object's detections are the same when the list is reversed.
  ASSERT_EQ(a.second.size(), r.second.size());
  for (const auto& [id, dets] : a.second) EXPECT_TRUE(sameDetections(dets, r.second.at(id))) << id;
}

}  // namespace
}  // namespace slammot::sim
