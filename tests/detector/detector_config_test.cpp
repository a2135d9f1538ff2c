#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/detector/detector_config.hpp"

namespace slammot::sim {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    detectorConfigFromYaml(yaml, "scenarios/x.yaml: detector");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(DetectorConfig, EmptySectionGivesDefaults) {
  const DetectorConfig c = detectorConfigFromYaml("", "here");
  EXPECT_EQ(c.profile.name, "pvrcnn");
  EXPECT_EQ(c.seed, 0u);
  EXPECT_TRUE(c.forced_gaps.empty());
}

TEST(DetectorConfig, ParsesEveryKey) {
  const DetectorConfig c = detectorConfigFromYaml(R"(
overrides: {recall_max: 0.8, center_sigma_along_m: 0.2}
profile: pointrcnn
seed: 42
random_miss_rate: 0.05
random_miss_mean_run_frames: 2
fp_rate_per_frame: 0.7
duplicate_rate: 0.03
ground_z_sensor_m: -1.9
forced_gaps:
  - {object_id: 3, start_frame: 10, length_frames: 4}
  - {start_frame: 50, length_frames: 2, repeat_every_frames: 30}
)",
                                                  "here");
  EXPECT_EQ(c.profile.name, "pointrcnn");
  EXPECT_EQ(c.profile.raw_score_kind, RawScoreKind::kLinear);
  EXPECT_DOUBLE_EQ(c.profile.recall_max, 0.8);  // override applies on the named profile
  EXPECT_DOUBLE_EQ(c.profile.center_sigma_along_m, 0.2);
  EXPECT_DOUBLE_EQ(c.profile.points_at_half_recall,
                   detectorProfileByName("pointrcnn").points_at_half_recall);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_DOUBLE_EQ(c.random_miss_rate, 0.05);
  EXPECT_DOUBLE_EQ(c.random_miss_mean_run_frames, 2.0);
  EXPECT_DOUBLE_EQ(c.profile.fp_rate_per_frame, 0.7);
  EXPECT_DOUBLE_EQ(c.profile.duplicate_rate, 0.03);
  EXPECT_DOUBLE_EQ(c.ground_z_sensor_m, -1.9);
  ASSERT_EQ(c.forced_gaps.size(), 2u);
  EXPECT_EQ(c.forced_gaps[0].object_id, 3);
  EXPECT_EQ(c.forced_gaps[0].start_frame, 10);
  EXPECT_EQ(c.forced_gaps[0].length_frames, 4);
  EXPECT_EQ(c.forced_gaps[1].object_id, -1);
  EXPECT_EQ(c.forced_gaps[1].repeat_every_frames, 30);
}

TEST(DetectorConfig, ForcedGapMembership) {
  const ForcedGap once{3, 10, 4};
  EXPECT_FALSE(inForcedGap(once, 3, 9));
  EXPECT_TRUE(inForcedGap(once, 3, 10));
  EXPECT_TRUE(inForcedGap(once, 3, 13));
  EXPECT_FALSE(inForcedGap(once, 3, 14));
  EXPECT_FALSE(inForcedGap(once, 4, 11));
  const ForcedGap every{-1, 30, 5, 45};  // gaps at 30-34, 75-79, 120-124, ...
  EXPECT_TRUE(inForcedGap(every, 7, 34));
  EXPECT_FALSE(inForcedGap(every, 7, 35));
  EXPECT_TRUE(inForcedGap(every, 7, 75));
  EXPECT_TRUE(inForcedGap(every, 8, 124));
  EXPECT_FALSE(inForcedGap(every, 8, 29));
  EXPECT_NE(errorOf("forced_gaps: [{length_frames: 5, repeat_every_frames: 5}]")
                .find("repeat_every_frames"),
            std::string::npos);
}

TEST(DetectorConfig, InlineCustomProfile) {
  const DetectorConfig c = detectorConfigFromYaml(
      "profile: {base: second, name: my_det, raw_score_kind: linear, recall_max: 0.6}", "here");
  EXPECT_EQ(c.profile.name, "my_det");
  EXPECT_EQ(c.profile.raw_score_kind, RawScoreKind::kLinear);
  EXPECT_DOUBLE_EQ(c.profile.recall_max, 0.6);
  EXPECT_DOUBLE_EQ(c.profile.yaw_flip_rate, detectorProfileByName("second").yaw_flip_rate);
}

TEST(DetectorConfig, ErrorsNameWhereAndKey) {
  std::string e = errorOf("profile: pvrcnn\nfp_rate: 0.2\n");
  EXPECT_NE(e.find("scenarios/x.yaml: detector"), std::string::npos) << e;
  EXPECT_NE(e.find("fp_rate"), std::string::npos) << e;

  e = errorOf("profile: yolo\n");
  EXPECT_NE(e.find("yolo"), std::string::npos) << e;
  EXPECT_NE(e.find("pvrcnn, pointrcnn, second"), std::string::npos) << e;

  e = errorOf("overrides: {recal_max: 0.9}\n");
  EXPECT_NE(e.find("recal_max"), std::string::npos) << e;
  e = errorOf("seed: abc\n");
  EXPECT_NE(e.find("seed"), std::string::npos) << e;
  e = errorOf("random_miss_rate: 1.5\n");
  EXPECT_NE(e.find("random_miss_rate"), std::string::npos) << e;
  e = errorOf("forced_gaps: [{object: 1}]\n");
  EXPECT_NE(e.find("object"), std::string::npos) << e;
  e = errorOf("overrides: {recall_max: .nan}\n");
  EXPECT_NE(e.find("recall_max"), std::string::npos) << e;
  e = errorOf("profile: {raw_score_kind: tanh}\n");
  EXPECT_NE(e.find("raw_score_kind"), std::string::npos) << e;
  EXPECT_NE(errorOf("[1, 2]").find("expected a map"), std::string::npos);
  EXPECT_NE(errorOf("a: [").find("malformed"), std::string::npos);
}

TEST(DetectorConfig, UnknownProfileNameListsValidNames) {
  try {
    detectorProfileByName("centerpoint");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pvrcnn, pointrcnn, second"), std::string::npos);
  }
}

// scenarios/detectors/<name>.yaml documents each built-in profile; they must not drift apart.
TEST(DetectorConfig, ProfileFilesEqualBuiltInProfiles) {
  std::vector<std::string> names = detectorProfileNames();
  for (const auto& n : detectorClassProfileNames()) names.push_back(n);
  for (const auto& name : names) {
    const std::string path =
        std::string(SLAMMOT_SOURCE_DIR) + "/scenarios/detectors/" + name + ".yaml";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::stringstream ss;
    ss << in.rdbuf();
    const DetectorProfile from_file = detectorProfileFromYaml(ss.str(), path);
    const DetectorProfile built_in = detectorProfileByName(name);
    EXPECT_EQ(from_file.name, built_in.name);
    EXPECT_EQ(from_file.raw_score_kind, built_in.raw_score_kind) << name;
    for (const auto& f : detectorProfileFields()) {
      EXPECT_DOUBLE_EQ(from_file.*(f.member), built_in.*(f.member)) << name << "." << f.key;
    }
  }
}

// Per-class detectors (issue 20): pedestrians and cyclists use their own profile when the
// config names one, everyone else (and everyone without) the main profile.
TEST(DetectorConfig, PerClassProfilesApplyToTheirKittiClassOnly) {
  const DetectorConfig none = detectorConfigFromYaml("{profile: pointrcnn}", "mem");
  EXPECT_FALSE(none.pedestrian_profile);
  EXPECT_EQ(none.profileFor(ObjectClass::kPedestrian).name, "pointrcnn");
  const DetectorConfig cfg = detectorConfigFromYaml(
      "{profile: pointrcnn, pedestrian_profile: pointrcnn-pedestrian,"
      " cyclist_profile: {base: pointrcnn-cyclist, recall_max: 0.5}}",
      "mem");
  EXPECT_EQ(cfg.profileFor(ObjectClass::kCar).name, "pointrcnn");
  EXPECT_EQ(cfg.profileFor(ObjectClass::kBus).name, "pointrcnn");
  EXPECT_EQ(cfg.profileFor(ObjectClass::kPedestrian).name, "pointrcnn-pedestrian");
  EXPECT_EQ(cfg.profileFor(ObjectClass::kCyclist).name, "pointrcnn-cyclist");
  EXPECT_EQ(cfg.profileFor(ObjectClass::kBicycle).name, "pointrcnn-cyclist");
  EXPECT_DOUBLE_EQ(cfg.profileFor(ObjectClass::kCyclist).recall_max, 0.5);
  try {
    detectorConfigFromYaml("{pedestrian_profile: centerpoint}", "scen.yaml");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'pedestrian_profile'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scen.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace slammot::sim
