#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "driver/run/eval_settings.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/run_command.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "sim/detector/detector_config.hpp"
#include "sim/detector/detector_profile.hpp"

namespace slammot::driver {
namespace {

/// A block as the scenario file would hand it over.
YamlBlock block(const std::string& text) {
  YamlBlock b;
  if (!text.empty()) b.node.reset(YAML::Load(text));
  return b;
}

TEST(YamlOverrides, DeepMergeKeepsUntouchedKeys) {
  YamlBlock merged = block("profile: pvrcnn\noverrides: {recall_max: 0.9, fp_rate_per_frame: 1}\n");
  mergeYamlOverride(merged, "overrides: {recall_max: 0.5}\nseed: 3\n", "test");
  EXPECT_TRUE(merged.overridden);
  const YAML::Node n = YAML::Load(merged.recordedText());
  EXPECT_EQ(n["profile"].as<std::string>(), "pvrcnn");
  EXPECT_DOUBLE_EQ(n["overrides"]["recall_max"].as<double>(), 0.5);
  EXPECT_DOUBLE_EQ(n["overrides"]["fp_rate_per_frame"].as<double>(), 1.0);
  EXPECT_EQ(n["seed"].as<int>(), 3);
}

TEST(YamlOverrides, SetDottedKeyCreatesMaps) {
  YamlBlock empty;
  EXPECT_EQ(empty.recordedText(), "");
  setYamlKey(empty, "overrides.recall_max", "0.7", "test");
  const YAML::Node n = empty.node;
  EXPECT_DOUBLE_EQ(n["overrides"]["recall_max"].as<double>(), 0.7);
  YamlBlock a = block("a: 1\n");
  setYamlKey(a, "b", "[1, 2]", "test");
  const YAML::Node list = a.node;
  EXPECT_EQ(list["b"].size(), 2u);
  EXPECT_EQ(list["a"].as<int>(), 1);
}

// A profile the file names extends, with the override on top: before, the map replaced the name
// and the run quietly used the default profile with one field set.
TEST(YamlOverrides, KeyUnderANamedProfileExtendsThatProfile) {
  YamlBlock b = block("profile: pointrcnn\ncyclist_profile: pointrcnn-cyclist\n");
  setYamlKey(b, "cyclist_profile.occlusion_bias_fraction", "0.25", "--set");
  const YAML::Node n = YAML::Load(b.recordedText());
  EXPECT_EQ(n["cyclist_profile"]["base"].as<std::string>(), "pointrcnn-cyclist");
  EXPECT_DOUBLE_EQ(n["cyclist_profile"]["occlusion_bias_fraction"].as<double>(), 0.25);
  const sim::DetectorConfig cfg = sim::detectorConfigFromNode(b.node, "test");
  ASSERT_TRUE(cfg.cyclist_profile.has_value());
  EXPECT_EQ(cfg.cyclist_profile->scope_half_length_m,
            sim::detectorProfileByName("pointrcnn-cyclist").scope_half_length_m);
  EXPECT_EQ(cfg.cyclist_profile->occlusion_bias_fraction, 0.25);
  // Any other value cannot take a key: an error naming it, not a silent replacement.
  YamlBlock v = block("seed: 3\n");
  try {
    setYamlKey(v, "seed.x", "1", "--set 'detector.seed.x=1'");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'seed'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--set 'detector.seed.x=1'"), std::string::npos);
  }
}

TEST(YamlOverrides, BadInputIsNamed) {
  YamlBlock a = block("a: 1\n");
  EXPECT_THROW(mergeYamlOverride(a, "[1, 2]", "--detector-override"), std::invalid_argument);
  EXPECT_THROW(mergeYamlOverride(a, "{unclosed", "--detector-override"), std::invalid_argument);
  YamlBlock empty;
  EXPECT_THROW(setYamlKey(empty, "a..b", "1", "--set"), std::invalid_argument);
  YamlBlock scalar = block("5");
  EXPECT_THROW(setYamlKey(scalar, "seed", "1", "--seed"), std::invalid_argument);
  EXPECT_THROW(parseSetOverride("detector.profile"), std::invalid_argument);
  EXPECT_THROW(parseSetOverride("sumo.seed=3"), std::invalid_argument);
  EXPECT_THROW(parseSetOverride("detector=3"), std::invalid_argument);
  const SetOverride s = parseSetOverride("evaluation.iou_threshold=0.25");
  EXPECT_EQ(s.block, "evaluation");
  EXPECT_EQ(s.path, "iou_threshold");
  EXPECT_EQ(s.value, "0.25");
}

TEST(ForcedGaps, YamlListTheDetectorAccepts) {
  const std::string gaps = forcedGapsYaml(5, 30, 0, 200);  // period 45: starts 30, 75, 120, 165
  YamlBlock detector;
  setYamlKey(detector, "forced_gaps", gaps, "t");
  const sim::DetectorConfig c = sim::detectorConfigFromNode(detector.node, "test");
  ASSERT_EQ(c.forced_gaps.size(), 4u);
  EXPECT_EQ(c.forced_gaps[1].start_frame, 75);
  EXPECT_EQ(c.forced_gaps[3].length_frames, 5);
  EXPECT_EQ(c.forced_gaps[0].object_id, -1);
  EXPECT_EQ(forcedGapsYaml(5, 30, 0, 20), "[]");
}

TEST(EvalSettings, ParsesKnownKeysAndRejectsOthers) {
  const EvalSettings s = evalSettingsFromYaml(
      "iou_threshold: 0.25\nsimilarity: iou_bev\nmin_points_on_object: 10\n", "scen.yaml");
  EXPECT_DOUBLE_EQ(s.iou_threshold, 0.25);
  EXPECT_EQ(s.similarity.kind, eval::SimilarityKind::kIouBev);
  EXPECT_EQ(s.min_points_on_object, 10);
  EXPECT_EQ(evalSettingsFromYaml("", "x").max_recovery_gap, 20);
  try {
    evalSettingsFromYaml("iou_treshold: 0.3\n", "scen.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("evaluation.iou_treshold"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("scen.yaml"), std::string::npos);
  }
  EXPECT_THROW(evalSettingsFromYaml("iou_threshold: 2\n", "x"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(evalSettingsFromYaml("", "x").view_fov_deg, 360.0);
  EXPECT_DOUBLE_EQ(evalSettingsFromYaml("view_fov_deg: 80\n", "x").view_fov_deg, 80.0);
  try {
    evalSettingsFromYaml("view_fov_deg: 0\n", "scen.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("evaluation.view_fov_deg"), std::string::npos);
  }
}

TEST(MethodNames, SelectionSyntax) {
  EXPECT_EQ(parseMethodSelection("all").size(), 5u);
  EXPECT_EQ(parseMethodSelection("conf,ab3dmot,conf"),
            (std::vector<PipelineMethod>{PipelineMethod::kConf, PipelineMethod::kAb3dmot}));
  EXPECT_EQ(allMethodNames(),
            (std::vector<std::string>{"conf", "conf-pred", "fg3dmot", "ab3dmot", "separate"}));
  try {
    parseMethodSelection("conf,kalman");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'kalman'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("conf-pred"), std::string::npos);
  }
  EXPECT_THROW(parseMethodSelection(""), std::invalid_argument);
}

}  // namespace
}  // namespace slammot::driver
