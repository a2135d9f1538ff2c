// scripts/kitti-detector-error-stats on the shared KITTI data: the per-class profiles
// (pointrcnn-pedestrian, pointrcnn-cyclist) hold the score figures it measures on the val split.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "sim/detector/detector_profile.hpp"
#include "test_paths.hpp"

namespace slammot::sim {
namespace {

YAML::Node errorStats(const std::string& cls) {
  static YAML::Node doc;
  static bool ran = false;  // one run of the script (5 s) for every lookup
  if (!ran) {
    ran = true;
    const auto out = std::filesystem::temp_directory_path() / "kitti-detector-error-stats-val.json";
    const std::string cmd =
        "/usr/bin/python3 '" +
        (test::sourceDir() / "scripts" / "kitti-detector-error-stats").string() + "' --kitti '" +
        test::kittiDir().string() + "' --json '" + out.string() + "' > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    doc = YAML::LoadFile(out.string());
  }
  for (const auto& c : doc)
    if (c["class"].as<std::string>() == cls) return c;
  ADD_FAILURE() << "no class " << cls;
  return {};
}

TEST(KittiDetectorErrorStats, ClassProfilesHoldTheValFigures) {
  SLAMMOT_REQUIRE_KITTI();
  for (const auto& [cls, name] :
       {std::pair<std::string, std::string>{"Pedestrian", "pointrcnn-pedestrian"},
        {"Cyclist", "pointrcnn-cyclist"}}) {
    const YAML::Node s = errorStats(cls);
    const DetectorProfile p = detectorProfileByName(name);
    // The flip and false-positive rates are fitted to `slammot fidelity`'s rows on the
    // train-minus-val split since (tests/fidelity/pointrcnn_rows_test.cpp checks them on val).
    // Raw scores are raw_score_scale * s + raw_score_offset: the floor. (The i.i.d. FP excess is
    // the single-frame chains': kitti_detector_stats_test.cpp.)
    EXPECT_NEAR(rawScoreFromLatent(p, p.score_floor), s["fp_score_min"].as<double>(), 0.01) << name;
    // Saturated recall near the unoccluded recall.
    EXPECT_NEAR(p.recall_max, s["recall_by_occlusion"]["0"].as<double>(), 0.03) << name;
  }
  EXPECT_NEAR(errorStats("Pedestrian")["recall"].as<double>(), 0.792, 0.001);
  EXPECT_NEAR(errorStats("Cyclist")["recall"].as<double>(), 0.959, 0.001);
}

}  // namespace
}  // namespace slammot::sim
