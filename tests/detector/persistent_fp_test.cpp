// Persistent false positives (issue 20): off by default and bit-identical to the emulator before
// them; when on, deterministic, world-anchored, with the configured lifetimes and visibility.

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "ghost_scene.hpp"

namespace slammot::sim {
namespace {

using test::configFor;
using test::ghostScene;

std::uint64_t streamHash(const DetectorConfig& cfg, int frames) {
  DetectorEmulator emu(cfg);
  std::uint64_t h = 1469598103934665603ULL;
  for (int f = 0; f < frames; ++f) {
    const test::GhostScene s = ghostScene(f);
    const auto dets = emu.detect(s.frame, s.gt);
    h = test::hashDetections(dets, emu.lastSourceIds(), h);
  }
  return h;
}

// Golden hashes of the emulator's output on this scene, recorded with the code before the
// persistent component existed (commit 5c93d77): disabled must keep every bit. The pointrcnn
// value was recorded again (phantoms off) when its profile was refitted to the fidelity rows, and
// both when false positives came to be placed per square metre of clutter (session 8), and
// pointrcnn once more when its i.i.d. scores became those of the single-frame chains, and again
// when its i.i.d. component became the single-box ghosts (rate and score).
TEST(PersistentFalsePositives, DisabledIsBitIdenticalToTheEmulatorBefore) {
  const std::uint64_t pointrcnn = streamHash(configFor("pointrcnn", 11), 60);
  const std::uint64_t pvrcnn = streamHash(configFor("pvrcnn", 3), 60);
  EXPECT_EQ(pointrcnn,
            0xc2e96f160a2562b5ULL);  // clutter weight r^2.25, i.i.d. = single-box ghosts (s9)
  EXPECT_EQ(pvrcnn, 0x3353b2fdb447ad98ULL);
}

DetectorConfig ghostConfig(std::uint64_t seed) {
  DetectorConfig cfg = configFor("pointrcnn", seed);
  cfg.persistent_fp_enabled = true;
  return cfg;
}

TEST(PersistentFalsePositives, SameSeedSamePhantomsBitForBit) {
  EXPECT_EQ(streamHash(ghostConfig(5), 80), streamHash(ghostConfig(5), 80));
  EXPECT_NE(streamHash(ghostConfig(5), 80), streamHash(ghostConfig(6), 80));
  EXPECT_NE(streamHash(ghostConfig(5), 80), streamHash(configFor("pointrcnn", 5), 80));
}

TEST(PersistentFalsePositives, EnablingThemLeavesEveryOtherDetectionAlone) {
  DetectorEmulator off(configFor("pointrcnn", 8)), on(ghostConfig(8));
  int phantoms = 0;
  for (int f = 0; f < 60; ++f) {
    const test::GhostScene s = ghostScene(f);
    const auto a = off.detect(s.frame, s.gt);
    const auto b = on.detect(s.frame, s.gt);
    ASSERT_GE(b.size(), a.size());
    const std::vector<Detection> b_head(b.begin(),
                                        b.begin() + static_cast<std::ptrdiff_t>(a.size()));
    EXPECT_EQ(test::hashDetections(a, off.lastSourceIds()),
              test::hashDetections(b_head, on.lastSourceIds()));
    for (std::size_t i = a.size(); i < b.size(); ++i) {
      EXPECT_GE(on.lastPhantomIds()[i], 0);
      EXPECT_EQ(on.lastSourceIds()[i], -1);  // a phantom is a false positive
    }
    phantoms += static_cast<int>(b.size() - a.size());
  }
  EXPECT_GT(phantoms, 20);
}

// Each class draws its phantoms from its own generator: more pedestrian phantoms leave every car
// phantom (and every other detection) bit-identical.
TEST(PersistentFalsePositives, OneClasssPhantomsLeaveTheOthersAlone) {
  auto carHash = [](double pedestrian_births) {
    DetectorConfig cfg = ghostConfig(43);
    cfg.pedestrian_profile = detectorProfileByName("pointrcnn-pedestrian");
    cfg.profile.persistent_fp.pedestrian.birth_rate_per_frame = pedestrian_births;
    DetectorEmulator emu(cfg);
    std::uint64_t h = 1469598103934665603ULL;
    int pedestrians = 0;
    for (int f = 0; f < 80; ++f) {
      const test::GhostScene s = ghostScene(f);
      const auto dets = emu.detect(s.frame, s.gt);
      std::vector<Detection> cars;
      std::vector<int> ids;
      for (std::size_t i = 0; i < dets.size(); ++i) {
        const bool pedestrian_phantom =
            emu.lastPhantomIds()[i] >= 0 && dets[i].cls == ObjectClass::kPedestrian;
        pedestrians += pedestrian_phantom;
        if (pedestrian_phantom || dets[i].cls != ObjectClass::kCar) continue;
        cars.push_back(dets[i]);
        ids.push_back(emu.lastPhantomIds()[i] >= 0);  // ids count every class's phantoms
      }
      h = test::hashDetections(cars, ids, h);
    }
    return std::make_pair(h, pedestrians);
  };
  const auto [few, few_pedestrians] = carHash(0.2);
  const auto [many, many_pedestrians] = carHash(0.8);
  EXPECT_GT(many_pedestrians, few_pedestrians + 10);
  EXPECT_EQ(few, many);
}

/// Reported frames per phantom id, in order.
std::map<int, std::vector<int>> phantomFrames(
    DetectorEmulator& emu, int frames, double ego_step_m,
    std::map<int, std::vector<Eigen::Vector3d>>* world = nullptr, int gap_from = -1,
    int gap_to = -1) {
  std::map<int, std::vector<int>> out;
  for (int f = 0; f < frames; ++f) {
    const test::GhostScene s = ghostScene(f, f < gap_from || f >= gap_to, 0, ego_step_m);
    const auto dets = emu.detect(s.frame, s.gt);
    for (std::size_t i = 0; i < dets.size(); ++i) {
      const int id = emu.lastPhantomIds()[i];
      if (id < 0) continue;
      out[id].push_back(f);
      if (world != nullptr) (*world)[id].push_back(s.gt.T_world_ego * dets[i].box_sensor.center_m);
    }
  }
  return out;
}

TEST(PersistentFalsePositives, ChainLengthsFollowTheConfiguredLifetime) {
  DetectorConfig cfg = ghostConfig(17);
  cfg.profile.fp_rate_per_frame = 0.0;
  cfg.profile.fp_rate_fov_deg = 360.0;  // births counted per sweep
  // Lifetime 2 + Geometric: mean 1 extra frame (p = 1/2), or 8 (p = 1/9) for a quarter of them.
  // No score noise: a frame whose score dips below the output floor is not written (a hole).
  cfg.profile.persistent_fp.car = {0.2, 2.0, 3.0, 0.1, 1.0, 0.0, 0.25, 10.0};
  cfg.profile.persistent_fp.pedestrian.birth_rate_per_frame = 0.0;
  cfg.profile.persistent_fp.cyclist.birth_rate_per_frame = 0.0;
  DetectorEmulator emu(cfg);
  const int frames = 8000;
  const auto chains = phantomFrames(emu, frames, 0.0);  // static ego: anchors always in view
  double sum = 0.0;
  int two = 0, at_least_5 = 0, at_least_10 = 0, shortest = 1000;
  for (const auto& [id, fr] : chains) {
    const int len = static_cast<int>(fr.size());
    EXPECT_EQ(fr.back() - fr.front() + 1, len) << id;  // consecutive frames, never a hole
    sum += len;
    two += len == 2;
    at_least_5 += len >= 5;
    at_least_10 += len >= 10;
    shortest = std::min(shortest, len);
  }
  const double n = static_cast<double>(chains.size());
  EXPECT_NEAR(n / frames, 0.2, 0.02);  // births: Poisson(0.2) per frame
  // Mixture: mean 0.75 * 3 + 0.25 * 10; P(L = 2) = 0.75 / 2 + 0.25 / 9; P(L >= k) =
  // 0.75 (1/2)^(k-2) + 0.25 (8/9)^(k-2). A single geometric of the same mean gives 0.27 at L = 2.
  EXPECT_NEAR(sum / n, 4.75, 0.4);  // sd of the mean ~0.13
  EXPECT_NEAR(two / n, 0.75 / 2 + 0.25 / 9, 0.04);
  EXPECT_NEAR(at_least_5 / n, 0.75 / 8 + 0.25 * std::pow(8.0 / 9.0, 3), 0.035);
  EXPECT_NEAR(at_least_10 / n, 0.75 / 256 + 0.25 * std::pow(8.0 / 9.0, 8), 0.025);
  EXPECT_EQ(shortest, 2);
}

// A flickering phantom (interior_detect_probability q) is reported on its first and last frame
// and on a share q of the frames between: the span keeps the configured lifetime.
TEST(PersistentFalsePositives, FlickerKeepsTheEndsAndSkipsInteriorFrames) {
  DetectorConfig cfg = ghostConfig(29);
  cfg.profile.fp_rate_per_frame = 0.0;
  cfg.profile.fp_rate_fov_deg = 360.0;
  cfg.profile.persistent_fp.car = {0.1, 12.0, 12.0, 0.1, 1.0, 0.0, 0.0, 12.0, 0.4};
  cfg.profile.persistent_fp.pedestrian.birth_rate_per_frame = 0.0;
  cfg.profile.persistent_fp.cyclist.birth_rate_per_frame = 0.0;
  DetectorEmulator emu(cfg);
  const int frames = 3000;
  const auto ghosts = phantomFrames(emu, frames, 0.0);
  int interior = 0, spans = 0, gapped = 0;
  for (const auto& [id, fr] : ghosts) {
    if (fr.front() + 12 > frames) continue;           // still alive when the run ends
    EXPECT_EQ(fr.back() - fr.front() + 1, 12) << id;  // first and last frame always reported
    interior += static_cast<int>(fr.size()) - 2;
    spans += 10;
    gapped += static_cast<int>(fr.size()) < 12;
  }
  ASSERT_GT(spans, 1000);
  EXPECT_NEAR(static_cast<double>(interior) / spans, 0.4, 0.03);
  EXPECT_GT(gapped, 0);
}

// A long-mode phantom flickers at its own rate and draws its score level from its own mean: all
// phantoms long here, against all short with otherwise the same settings.
TEST(PersistentFalsePositives, TheLongModeHasItsOwnFlickerAndScore) {
  auto measure = [](double long_fraction) {
    DetectorConfig cfg = ghostConfig(37);
    cfg.profile.fp_rate_per_frame = 0.0;
    cfg.profile.fp_rate_fov_deg = 360.0;
    cfg.profile.persistent_fp.car = {0.1, 12.0, 12.0, 0.1, 0.5, 0.0, long_fraction, 12.0, 0.4};
    cfg.profile.persistent_fp.car.long_score_mean_excess = 3.0;
    cfg.profile.persistent_fp.car.long_interior_detect_probability = 0.9;
    cfg.profile.persistent_fp.pedestrian.birth_rate_per_frame = 0.0;
    cfg.profile.persistent_fp.cyclist.birth_rate_per_frame = 0.0;
    DetectorEmulator emu(cfg);
    std::map<int, std::pair<int, int>> reports;  // id -> first frame, reports
    double score = 0.0;
    int n = 0;
    for (int f = 0; f < 2000; ++f) {
      const test::GhostScene s = ghostScene(f, true, 6, 0.0);  // anchors stay in view
      const auto dets = emu.detect(s.frame, s.gt);
      for (std::size_t i = 0; i < dets.size(); ++i) {
        const int id = emu.lastPhantomIds()[i];
        if (id < 0) continue;
        auto& r = reports.emplace(id, std::make_pair(f, 0)).first->second;
        ++r.second;
        score += dets[i].raw_score;
        ++n;
      }
    }
    int interior = 0, whole = 0;
    for (const auto& [id, r] : reports) {
      if (r.first + 12 > 2000) continue;  // still alive when the run ends
      interior += r.second - 2;
      ++whole;
    }
    return std::make_pair(static_cast<double>(interior) / (10.0 * whole), score / n);
  };
  const auto [long_share, long_score] = measure(1.0);
  const auto [short_share, short_score] = measure(0.0);
  EXPECT_NEAR(long_share, 0.9, 0.03);
  EXPECT_NEAR(short_share, 0.4, 0.03);
  // PointRCNN's raw score is 2 x the latent logit plus an offset: levels of mean 3 against 0.5.
  EXPECT_NEAR(long_score - short_score, 2.0 * (3.0 - 0.5), 1.2);  // ~200 levels each
}

TEST(PersistentFalsePositives, PhantomsStayPutInTheWorldAndJitterAsConfigured) {
  DetectorConfig cfg = ghostConfig(23);
  cfg.profile.persistent_fp.car = {0.3, 8.0, 8.0, 0.1, 1.0, 0.3, 0.0, 8.0};
  DetectorEmulator emu(cfg);
  std::map<int, std::vector<Eigen::Vector3d>> world;
  phantomFrames(emu, 300, 0.3, &world);  // the ego moves 0.3 m a frame
  double sq = 0.0;
  int n = 0;
  for (const auto& [id, pts] : world) {
    if (pts.size() < 2) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    for (const auto& p : pts) {
      sq += (p - mean).head<2>().squaredNorm();
      n += 2;
    }
  }
  ASSERT_GT(n, 400);
  // About-the-mean spread of 8 i.i.d. draws is sigma sqrt(7/8); the ego's 2.4 m would show.
  EXPECT_NEAR(std::sqrt(sq / n), 0.1 * std::sqrt(7.0 / 8.0), 0.015);
}

TEST(PersistentFalsePositives, NotReportedWhileTheirAnchorIsOutOfView) {
  DetectorConfig cfg = ghostConfig(31);
  cfg.profile.persistent_fp.car = {1.0, 40.0, 40.0, 0.05, 1.0, 0.3, 0.0, 40.0};  // outlive the gap
  DetectorEmulator emu(cfg);
  std::map<int, std::vector<Eigen::Vector3d>> world;
  const auto chains = phantomFrames(emu, 40, 0.0, &world, 10, 20);  // wall hidden in 10..19
  int wall_resumed = 0, parked_in_gap = 0;
  for (const auto& [id, fr] : chains) {
    const bool on_wall = std::abs((test::testEgoPose().inverse() * world[id][0]).x() - 25.0) < 1.5;
    const bool in_gap = std::any_of(fr.begin(), fr.end(), [](int f) { return f >= 10 && f < 20; });
    if (on_wall) {
      EXPECT_FALSE(in_gap) << id;
      wall_resumed += fr.front() < 10 && fr.back() >= 20;
    } else {
      parked_in_gap += in_gap;
    }
  }
  EXPECT_GT(wall_resumed, 1);   // the same phantom comes back when its wall does
  EXPECT_GT(parked_in_gap, 0);  // phantoms on the visible parked car stay reported
}

std::string yamlError(const std::string& yaml) {
  try {
    detectorConfigFromYaml(yaml, "scenarios/x.yaml: detector");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PersistentFalsePositives, YamlEnablesOverridesAndNamesTheBadKey) {
  EXPECT_FALSE(detectorConfigFromYaml("profile: pvrcnn", "x").persistent_fp_enabled);
  EXPECT_TRUE(detectorConfigFromYaml("profile: pointrcnn", "x").persistent_fp_enabled);
  EXPECT_FALSE(detectorConfigFromYaml(
                   "profile: pointrcnn\npersistent_false_positives: {enabled: false}", "x")
                   .persistent_fp_enabled);
  const DetectorConfig c = detectorConfigFromYaml(
      "profile: pointrcnn\npersistent_false_positives: {enabled: true, anchor_radius_m: 2,\n"
      "  car: {short_mean_lifetime_frames: 5, long_lifetime_fraction: 0.5, birth_rate_per_frame: "
      "0.1}}",
      "x");
  EXPECT_TRUE(c.persistent_fp_enabled);
  EXPECT_EQ(c.profile.persistent_fp.car.short_mean_lifetime_frames, 5.0);
  EXPECT_EQ(c.profile.persistent_fp.car.long_lifetime_fraction, 0.5);
  EXPECT_EQ(c.profile.persistent_fp.car.birth_rate_per_frame, 0.1);
  EXPECT_EQ(c.profile.persistent_fp.anchor_radius_m, 2.0);
  // The long mode's own score and flicker: set, or the short mode's when not.
  const PersistentFpClass m = detectorConfigFromYaml(
                                  "profile: pointrcnn\npersistent_false_positives: {cyclist: "
                                  "{long_score_mean_excess: 2.5, score_mean_excess: 0.5,\n"
                                  "  interior_detect_probability: 0.6}}",
                                  "x")
                                  .profile.persistent_fp.cyclist;
  EXPECT_EQ(m.scoreMeanExcess(true), 2.5);
  EXPECT_EQ(m.scoreMeanExcess(false), 0.5);
  EXPECT_EQ(m.interiorDetectProbability(true), 0.6);
  EXPECT_EQ(m.interiorDetectProbability(false), 0.6);
  EXPECT_EQ(c.profile.persistent_fp.pedestrian.long_mean_lifetime_frames,
            detectorProfileByName("pointrcnn").persistent_fp.pedestrian.long_mean_lifetime_frames);
  const std::pair<const char*, const char*> cases[] = {
      {"car: {short_mean_lifetime_frames: 1.5}",
       "'persistent_false_positives.car.short_mean_lifetime_frames'"},
      {"car: {long_mean_lifetime_frames: 1}",
       "'persistent_false_positives.car.long_mean_lifetime_frames'"},
      {"cyclist: {long_lifetime_fraction: 1.2}",
       "'persistent_false_positives.cyclist.long_lifetime_fraction'"},
      {"pedestrian: {lifetime: 3}", "'persistent_false_positives.pedestrian.lifetime'"},
      {"cyclist: {birth_rate_per_frame: -1}",
       "'persistent_false_positives.cyclist.birth_rate_per_frame'"},
      {"car: {min_lifetime_frames: 2.5}", "'persistent_false_positives.car.min_lifetime_frames'"},
      {"car: {jitter_sigma_m: abc}", "'persistent_false_positives.car.jitter_sigma_m'"},
      {"car: {interior_detect_probability: 0}",
       "'persistent_false_positives.car.interior_detect_probability'"},
      {"car: {long_interior_detect_probability: 1.5}",
       "'persistent_false_positives.car.long_interior_detect_probability'"},
      {"pedestrian: {long_score_mean_excess: 0}",
       "'persistent_false_positives.pedestrian.long_score_mean_excess'"},
      {"enabled: maybe", "'persistent_false_positives.enabled'"},
      {"anchor_radius_m: 0", "'persistent_false_positives.anchor_radius_m'"},
      {"anchor_min_points: 0.5", "'persistent_false_positives.anchor_min_points'"},
      {"lifetime: 3", "'persistent_false_positives.lifetime'"},
  };
  for (const auto& [body, key] : cases) {
    const std::string err = yamlError(std::string("persistent_false_positives: {") + body + "}");
    EXPECT_NE(err.find(key), std::string::npos) << body << " -> " << err;
    EXPECT_NE(err.find("scenarios/x.yaml"), std::string::npos) << err;
  }
  EXPECT_NE(yamlError("persistent_false_positives: true").find("'persistent_false_positives'"),
            std::string::npos);
}

}  // namespace
}  // namespace slammot::sim
