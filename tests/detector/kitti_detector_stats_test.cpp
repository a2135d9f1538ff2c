// scripts/kitti-detector-stats on the shared KITTI data: it reproduces the val figures issue 20
// quotes (measured independently), and the pointrcnn profile's phantoms hold what it measures on
// their fit sets: cars on the tuning split, pedestrians and cyclists on all 21 training sequences
// (docs/fidelity.md, "Fit sets").

#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "sim/detector/detector_profile.hpp"
#include "test_paths.hpp"

namespace slammot::sim {
namespace {

/// Runs the script and returns its --json output (JSON parses as YAML).
YAML::Node runStats(const std::string& seqmap) {
  const auto out =
      std::filesystem::temp_directory_path() /
      ("kitti-detector-stats-" + std::to_string(std::hash<std::string>{}(seqmap)) + ".json");
  const std::string cmd = "/usr/bin/python3 '" +
                          (test::sourceDir() / "scripts" / "kitti-detector-stats").string() +
                          "' --kitti '" + test::kittiDir().string() + "' --seqmap '" + seqmap +
                          "' --json '" + out.string() + "' > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return YAML::LoadFile(out.string());
}

YAML::Node classOf(const YAML::Node& doc, const std::string& cls) {
  for (const auto& c : doc["classes"]) {
    if (c["class"].as<std::string>() == cls) return c;
  }
  ADD_FAILURE() << "no class " << cls;
  return {};
}

TEST(KittiDetectorStats, ReproducesTheValCarFiguresOfIssue20) {
  SLAMMOT_REQUIRE_KITTI();
  const YAML::Node car = classOf(
      runStats((test::kittiDir() / "seqmaps" / "evaluate_tracking.seqmap.val").string()), "Car");
  EXPECT_NEAR(car["fp_per_frame"].as<double>(), 2.72, 0.005);
  EXPECT_NEAR(car["next_frame_recurrence"].as<double>(), 0.31, 0.005);
  EXPECT_NEAR(car["fp_share_in_chains_ge3"].as<double>(), 0.28, 0.005);
  EXPECT_NEAR(car["fp_share_in_chains_ge5"].as<double>(), 0.16, 0.005);
  EXPECT_EQ(car["chain_length_max"].as<int>(), 68);
}

TEST(KittiDetectorStats, PointrcnnPhantomsHoldTheirFitSetFigures) {
  SLAMMOT_REQUIRE_KITTI();
  const DetectorProfile p = detectorProfileByName("pointrcnn");
  const YAML::Node tuning =
      runStats((test::sourceDir() / "eval" / "kitti" / "seqmap.train-minus-val").string());
  const YAML::Node all =
      runStats((test::kittiDir() / "seqmaps" / "evaluate_tracking.seqmap.training").string());
  const std::tuple<const char*, const PersistentFpClass*, const YAML::Node*> classes[] = {
      {"Car", &p.persistent_fp.car, &tuning},
      {"Pedestrian", &p.persistent_fp.pedestrian, &all},
      {"Cyclist", &p.persistent_fp.cyclist, &all}};
  for (const auto& [name, c, doc] : classes) {
    const YAML::Node s = classOf(*doc, name);
    // Phantoms are the ghosts of >= 2 boxes (chains joined over missed frames): their score as
    // measured; lifetimes and hit rate inside the span at least the measured ones (a measured
    // span is already cut where the ghost left view, and the emulator cuts it again); births at
    // most the measured ones (more land in view than the sweep's share: the fidelity row judges).
    EXPECT_LE(c->birth_rate_per_frame, s["ghost_multi_births_per_frame"].as<double>() + 1e-3)
        << name;
    EXPECT_GE(c->birth_rate_per_frame, 0.7 * s["ghost_multi_births_per_frame"].as<double>())
        << name;
    const YAML::Node fit = s["ghost_lifetime_fit"];
    EXPECT_EQ(c->min_lifetime_frames, fit["min"].as<double>()) << name;
    EXPECT_GE(c->short_mean_lifetime_frames, fit["short_mean"].as<double>()) << name;
    EXPECT_NEAR(c->long_lifetime_fraction, fit["long_fraction"].as<double>(), 1e-3) << name;
    EXPECT_GE(c->long_mean_lifetime_frames, fit["long_mean"].as<double>()) << name;
    const double hit_rate = s["ghost_interior_hit_rate"].as<double>();
    EXPECT_LT(hit_rate, 0.8) << name;  // real ghosts flicker
    EXPECT_NEAR(c->jitter_sigma_m, s["jitter_sigma_from_steps_m"].as<double>(), 1e-3) << name;
    // Raw-score units over the profile's linear raw-score scale give logit units. A class whose
    // long mode has its own score and flicker takes each mode's from the ghosts that mode
    // explains (the long ones score higher and flicker less); else both from all ghosts.
    const double scale = p.raw_score_scale;
    if (c->long_score_mean_excess || c->long_interior_detect_probability) {
      EXPECT_NEAR(c->score_mean_excess, s["ghost_short_score_mean_excess"].as<double>() / scale,
                  1e-3)
          << name;
      EXPECT_NEAR(c->scoreMeanExcess(true), s["ghost_long_score_mean_excess"].as<double>() / scale,
                  1e-3)
          << name;
      EXPECT_GE(c->interior_detect_probability, s["ghost_short_interior_hit_rate"].as<double>())
          << name;
      EXPECT_GE(c->interiorDetectProbability(true), s["ghost_long_interior_hit_rate"].as<double>())
          << name;
      EXPECT_GT(s["ghost_long_score_mean_excess"].as<double>(),
                s["ghost_short_score_mean_excess"].as<double>() + 0.5)
          << name;
    } else {
      EXPECT_GE(c->interior_detect_probability, hit_rate) << name;
      EXPECT_NEAR(c->score_mean_excess, s["ghost_multi_score_mean_excess"].as<double>() / scale,
                  1e-3)
          << name;
    }
    EXPECT_NEAR(c->score_sigma, s["ghost_multi_score_sd_within"].as<double>() / p.raw_score_scale,
                1e-3)
        << name;
  }
}

// The i.i.d. component stands for the single-box ghosts alone, which score lower than the
// ghosts of several boxes: its excess is theirs, not that of every false positive.
TEST(KittiDetectorStats, IidFalsePositivesScoreAsTheSingleBoxGhosts) {
  SLAMMOT_REQUIRE_KITTI();
  const YAML::Node tuning =
      runStats((test::sourceDir() / "eval" / "kitti" / "seqmap.train-minus-val").string());
  const YAML::Node all =
      runStats((test::kittiDir() / "seqmaps" / "evaluate_tracking.seqmap.training").string());
  const std::tuple<const char*, const char*, const YAML::Node*> classes[] = {
      {"Car", "pointrcnn", &tuning},
      {"Pedestrian", "pointrcnn-pedestrian", &all},
      {"Cyclist", "pointrcnn-cyclist", &all}};
  for (const auto& [name, profile, doc] : classes) {
    const YAML::Node s = classOf(*doc, name);
    const DetectorProfile p = detectorProfileByName(profile);
    const double single = s["ghost_single_score_mean_excess"].as<double>();
    EXPECT_NEAR(p.raw_score_scale * p.fp_score_mean_excess, single, 0.01) << name;
    EXPECT_NEAR(p.fp_rate_per_frame, s["ghost_single_per_frame"].as<double>(), 1e-3) << name;
    EXPECT_LT(single, s["fp_score_mean_excess"].as<double>() - 0.3) << name;
  }
}

}  // namespace
}  // namespace slammot::sim
