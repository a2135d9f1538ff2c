// The core's configs from YAML (driver/run/core_settings.hpp): the field table, its errors, the
// validators behind it, and the paths that feed it (scenario blocks, --set, studies).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "driver/run/core_settings.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/resolved_run.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "driver/sweep/study.hpp"
#include "sim/scenario/scenario.hpp"
#include "test_paths.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

/// The message of the std::invalid_argument `f` throws ("" when it does not throw).
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// A block as the scenario file would hand it over ("" = absent).
YamlBlock block(const std::string& text) {
  YamlBlock b;
  if (!text.empty()) b.node.reset(YAML::Load(text));
  return b;
}

CoreBlocks blocks(const std::string& tracker, const std::string& odometry = "",
                  const std::string& joint = "") {
  return {block(tracker), block(odometry), block(joint)};
}

SlamMotConfig applied(const std::string& tracker, const std::string& odometry = "",
                      const std::string& joint = "", PipelineMethod m = PipelineMethod::kConf) {
  SlamMotConfig c = slamMotConfigFor(m);
  applyCoreSettings(blocks(tracker, odometry, joint), "test.yaml", c);
  return c;
}

TEST(CoreSettings, EmptyBlocksKeepTheMethodDefaults) {
  const SlamMotConfig c = applied("", "", "", PipelineMethod::kConfPred);
  const SlamMotConfig d = slamMotConfigFor(PipelineMethod::kConfPred);
  EXPECT_EQ(c.tracker.confidence.beta, d.tracker.confidence.beta);
  EXPECT_FALSE(c.tracker.confidence.use_detection_covariance);  // conf-pred's default survives
  EXPECT_EQ(c.odometry.voxel_size_m, d.odometry.voxel_size_m);
  EXPECT_EQ(c.joint.window_keyframes, d.joint.window_keyframes);
}

TEST(CoreSettings, FieldsOfEveryTypeAndNestedBlocksLand) {
  const SlamMotConfig c = applied(
      "beta: 20\nconfirm_hits: 2\nclass_aware: false\n"
      "detection_noise: {sigma_along_ray_m: 0.45}\n"
      "process_noise.sigma_omega_radps_per_sqrt_s: 0.7\n"
      "ab3dmot: {min_hits: 1, iou_threshold: 0.1}\n",
      "voxel_size_m: 0.8\ndeskew: false\n", "window_keyframes: 12\n");
  EXPECT_DOUBLE_EQ(c.tracker.confidence.beta, 20.0);
  EXPECT_EQ(c.tracker.classes.car.confirm_hits, 2);
  EXPECT_FALSE(c.tracker.lifecycle.class_aware);
  EXPECT_DOUBLE_EQ(c.tracker.classes.car.detection_noise.sigma_along_ray_m, 0.45);
  EXPECT_DOUBLE_EQ(c.tracker.classes.car.detection_noise.sigma_across_ray_m,
                   0.20);  // untouched neighbour
  EXPECT_DOUBLE_EQ(c.tracker.classes.car.process_noise.sigma_omega_radps_per_sqrt_s, 0.7);
  EXPECT_EQ(c.tracker.ab3dmot.min_hits, 1);
  EXPECT_DOUBLE_EQ(c.tracker.ab3dmot.iou_threshold, 0.1);
  EXPECT_DOUBLE_EQ(c.odometry.voxel_size_m, 0.8);
  EXPECT_FALSE(c.odometry.deskew);
  EXPECT_EQ(c.joint.window_keyframes, 12);
}

/// The `double|int|bool name = ...;` members of each struct in a core header, keyed by struct.
std::map<std::string, std::vector<std::string>> headerFields(const std::string& header) {
  std::ifstream in(slammot::test::sourceDir() / "slammot" / "include" / "slammot" / header);
  std::stringstream text;
  text << in.rdbuf();
  static const std::regex kStruct(R"(^struct (\w+) \{)"),
      kField(R"(^\s+(double|int|bool) (\w+) =)");
  std::map<std::string, std::vector<std::string>> out;
  std::string current;
  std::smatch m;
  for (std::string line; std::getline(text, line);) {
    if (std::regex_search(line, m, kStruct))
      current = m[1];
    else if (std::regex_search(line, m, kField))
      out[current].push_back(m[2]);
  }
  return out;
}

// A field added to a config struct must be added to the table (core_setting_fields.cpp) too.
TEST(CoreSettings, TheTableKnowsEveryFieldOfTheCoreHeaders) {
  const std::map<std::string, std::pair<std::string, std::string>> blocks = {
      {"TrackerConfig", {"tracker", ""}},
      {"ConfidenceConfig", {"tracker", ""}},  // the groups' YAML names are flat
      {"GateConfig", {"tracker", ""}},
      {"LifecycleConfig", {"tracker", ""}},
      {"WindowConfig", {"tracker", ""}},
      {"UnknownEgoConfig", {"tracker", "unknown_ego_"}},
      {"DetectionNoiseConfig", {"tracker", "detection_noise."}},
      {"CtrvNoiseConfig", {"tracker", "process_noise."}},
      {"ClassModel", {"tracker", "classes.cyclist."}},
      {"Ab3dmotConfig", {"tracker", "ab3dmot."}},
      {"OdometryConfig", {"odometry", ""}},
      {"JointConfig", {"joint", ""}}};
  std::size_t checked = 0;
  for (const char* header : {"tracking/tracker_config.hpp", "tracking/class_model.hpp",
                             "odometry/odometry_config.hpp", "joint/joint_config.hpp"}) {
    for (const auto& [name, fields] : headerFields(header)) {
      ASSERT_TRUE(blocks.count(name)) << header << ": struct " << name;
      const auto& [block, prefix] = blocks.at(name);
      for (const std::string& f : fields) {
        if (block == "odometry" && f == "remove_dynamic") continue;  // --keep-dynamic-points
        CoreBlocks core;
        coreBlock(core, block) =
            slammot::driver::block(prefix + f + ": 1\n");  // a value error is fine, not unknown
        SlamMotConfig c = slamMotConfigFor(PipelineMethod::kConf);
        const std::string e = errorOf([&] { applyCoreSettings(core, "t", c); });
        EXPECT_EQ(e.find("unknown key"), std::string::npos) << e;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 90u);
}

TEST(CoreSettings, UnknownKeyNamesTheDottedKeyAndTheNearestName) {
  const std::string e = errorOf([] { applied("betta: 1\n"); });
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'tracker.betta'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'tracker.beta'"), std::string::npos) << e;
  const std::string nested = errorOf([] { applied("detection_noise: {sigma_z: 1}\n"); });
  EXPECT_NE(nested.find("'tracker.detection_noise.sigma_z'"), std::string::npos) << nested;
  const std::string far = errorOf([] { applied("", "", "completely_different_key: 1\n"); });
  EXPECT_NE(far.find("'joint.completely_different_key'"), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(errorOf([] { applied("", "voxel: 1\n"); }).find("'odometry.voxel'"), std::string::npos);
}

TEST(CoreSettings, WrongTypesNameKeyAndValue) {
  const std::string e = errorOf([] { applied("beta: high\n"); });
  EXPECT_NE(e.find("tracker.beta"), std::string::npos) << e;
  EXPECT_NE(e.find("'high'"), std::string::npos) << e;
  const std::string i = errorOf([] { applied("confirm_hits: 2.5\n"); });
  EXPECT_NE(i.find("tracker.confirm_hits"), std::string::npos) << i;
  EXPECT_NE(i.find("integer"), std::string::npos) << i;
  EXPECT_NE(errorOf([] { applied("class_aware: 3\n"); }).find("true or false"), std::string::npos);
  EXPECT_NE(errorOf([] { applied("beta: .inf\n"); }).find("finite"), std::string::npos);
  EXPECT_NE(errorOf([] { applied("beta: [1, 2]\n"); }).find("'[1, 2]'"), std::string::npos);
  EXPECT_NE(errorOf([] { applied("ab3dmot: 3\n"); }).find("a mapping"), std::string::npos);
  EXPECT_NE(errorOf([] { applied("[1, 2]\n"); }).find("not a mapping"), std::string::npos);
}

TEST(CoreSettings, MethodAndDynamicRemovalAreNotSettable) {
  EXPECT_NE(errorOf([] { applied("method: ab3dmot\n"); }).find("--method"), std::string::npos);
  EXPECT_NE(errorOf([] { applied("", "remove_dynamic: false\n"); }).find("--keep-dynamic-points"),
            std::string::npos);
}

TEST(CoreSettings, ValuesOutOfRangeAreRejectedOnce) {
  const std::string e = errorOf([] { applied("alpha: 2\n"); });
  EXPECT_NE(e.find("test.yaml: tracker.alpha must be in [0, 1] (got 2)"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { applied("", "voxel_size_m: -1\n"); }).find("odometry.voxel_size_m"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] { applied("", "", "window_keyframes: 1\n"); }).find("joint.window_keyframes"),
      std::string::npos);
}

TEST(CoreSettings, Ab3dmotReportingFollowsItsMaxAge) {
  const SlamMotConfig ab =
      applied("ab3dmot: {max_age_frames: 4}\n", "", "", PipelineMethod::kAb3dmot);
  EXPECT_EQ(ab.tracker.classes.car.max_reported_misses, 3);
  const SlamMotConfig both = applied("ab3dmot: {max_age_frames: 4}\nmax_reported_misses: 0\n", "",
                                     "", PipelineMethod::kAb3dmot);
  EXPECT_EQ(both.tracker.classes.car.max_reported_misses, 0);
  const SlamMotConfig conf = applied("ab3dmot: {max_age_frames: 4}\n");
  EXPECT_EQ(conf.tracker.classes.car.max_reported_misses,
            slamMotConfigFor(PipelineMethod::kConf).tracker.classes.car.max_reported_misses);
}

TEST(ValidateTrackerConfig, DefaultsPassAndEachRuleNamesItsField) {
  for (const TrackerMethod m : {TrackerMethod::kConf, TrackerMethod::kConfPred,
                                TrackerMethod::kFg3dmot, TrackerMethod::kAb3dmot})
    EXPECT_NO_THROW(validateTrackerConfig(trackerConfigFor(m)));
  TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  c.confidence.alpha = 2.0;
  EXPECT_EQ(errorOf([&] { validateTrackerConfig(c); }), "tracker.alpha must be in [0, 1] (got 2)");
  c = trackerConfigFor(TrackerMethod::kConf);
  c.confidence.min_covariance_scale = 100.0;
  EXPECT_NE(errorOf([&] { validateTrackerConfig(c); }).find("max_covariance_scale"),
            std::string::npos);
  c = trackerConfigFor(TrackerMethod::kConf);
  c.window.window_frames = 1;
  EXPECT_NE(errorOf([&] { validateTrackerConfig(c); }).find("tracker.window_frames"),
            std::string::npos);
  c = trackerConfigFor(TrackerMethod::kConf);
  c.classes.car.process_noise.sigma_v_mps_per_sqrt_s = 0.0;
  EXPECT_NE(errorOf([&] { validateTrackerConfig(c); }).find("process_noise.sigma_v_mps_per_sqrt_s"),
            std::string::npos);
  c = trackerConfigFor(TrackerMethod::kConf);
  c.lifecycle.output_lag_frames = -1;
  EXPECT_NE(errorOf([&] { validateTrackerConfig(c); }).find("tracker.output_lag_frames"),
            std::string::npos);
  c = trackerConfigFor(TrackerMethod::kAb3dmot);
  c.ab3dmot.min_hits = 0;
  EXPECT_NE(errorOf([&] { validateTrackerConfig(c); }).find("ab3dmot.min_hits"), std::string::npos);
}

TEST(CoreSettings, SetOverridesReachTheBlocks) {
  const SetOverride s = parseSetOverride("tracker.beta=20");
  EXPECT_EQ(s.block, "tracker");
  EXPECT_EQ(s.path, "beta");
  EXPECT_EQ(s.value, "20");
  EXPECT_NO_THROW(parseSetOverride("odometry.voxel_size_m=0.8"));
  EXPECT_NO_THROW(parseSetOverride("joint.window_keyframes=10"));
  CoreBlocks core = blocks("beta: 10\n");
  const SetOverride nested = parseSetOverride("tracker.detection_noise.sigma_along_ray_m=0.5");
  setYamlKey(coreBlock(core, nested.block), nested.path, nested.value, "--set");
  SlamMotConfig c = slamMotConfigFor(PipelineMethod::kConf);
  applyCoreSettings(core, "--set", c);
  EXPECT_DOUBLE_EQ(c.tracker.confidence.beta, 10.0);
  EXPECT_DOUBLE_EQ(c.tracker.classes.car.detection_noise.sigma_along_ray_m, 0.5);
  EXPECT_FALSE(isCoreBlock("detector"));
  EXPECT_THROW(coreBlock(core, "detector"), std::invalid_argument);
}

TEST(CoreSettings, CheckRunsOnTheSelectedMethods) {
  const std::vector<MethodSetup> two =
      resolveMethods({PipelineMethod::kConf, PipelineMethod::kAb3dmot}, blocks("beta: 20\n"), "w");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].name(), "ab3dmot");
  EXPECT_DOUBLE_EQ(two[0].config.tracker.confidence.beta, 20.0);
  EXPECT_NE(errorOf([] {
              resolveMethods(allMethods(), blocks("betta: 20\n"), "w");
            }).find("tracker.betta"),
            std::string::npos);
  EXPECT_THROW(parseMethodSelection("kalman"), std::invalid_argument);
  EXPECT_FALSE(resolveMethods({PipelineMethod::kConf}, {}, "w", false)
                   .front()
                   .config.remove_dynamic_points);  // --keep-dynamic-points
}

/// A 5 s scenario on the smoke network with the given core blocks; returns its path.
std::string smokeScenarioWith(const std::string& dir_name, const std::string& blocks) {
  const fs::path dir = fs::temp_directory_path() / dir_name;
  fs::create_directories(dir);
  const fs::path smoke = slammot::test::sourceDir() / "scenarios" / "smoke";
  std::ofstream(dir / "scenario.yaml")
      << "sumo:\n  net: " << (smoke / "smoke.net.xml").string()
      << "\n  routes: " << (smoke / "smoke.rou.xml").string() << "\nego: ego\nduration_s: 5\n"
      << blocks;
  return (dir / "scenario.yaml").string();
}

TEST(CoreSettings, ScenarioCarriesTheCoreBlocks) {
  RunOptions o;
  o.scenario = smokeScenarioWith(
      "slammot_core_settings_test",
      "tracker:\n  beta: 20\n  ab3dmot: {min_hits: 2}\nodometry: {voxel_size_m: 0.9}\n"
      "joint: {window_keyframes: 9}\n");
  o.methods = "conf";
  const ResolvedRun run = resolveRun(o);
  ASSERT_EQ(run.methods.size(), 1u);
  const SlamMotConfig& c = run.methods.front().config;
  EXPECT_DOUBLE_EQ(c.tracker.confidence.beta, 20.0);
  EXPECT_EQ(c.tracker.ab3dmot.min_hits, 2);
  EXPECT_DOUBLE_EQ(c.odometry.voxel_size_m, 0.9);
  EXPECT_EQ(c.joint.window_keyframes, 9);
  o.scenario = "smoke";
  EXPECT_EQ(resolveRun(o).core.odometry.recordedText(), "");  // no block: the defaults
}

// A scenario's tracker block (and --set tracker.*) applies to every method, so it can hand the
// baselines conf's report rule; --tracker-defaults gives each method its own defaults instead.
TEST(CoreSettings, TrackerDefaultsIgnoreTheScenarioTrackerBlock) {
  RunOptions o;
  o.scenario = smokeScenarioWith(
      "slammot_core_settings_defaults_test",
      "tracker: {beta: 20, report_min_mean_confidence: 0.4}\nodometry: {voxel_size_m: 0.9}\n");
  o.methods = "conf,fg3dmot";
  const auto report = [](const ResolvedRun& r, std::size_t i) {
    return r.methods.at(i).config.tracker.classes.car.report_min_mean_confidence;
  };
  const ResolvedRun as_file = resolveRun(o);
  EXPECT_DOUBLE_EQ(report(as_file, 0), 0.4);
  EXPECT_DOUBLE_EQ(report(as_file, 1), 0.4);  // the file's rule reaches fg3dmot too
  o.tracker_defaults = true;
  const ResolvedRun defaults = resolveRun(o);
  const SlamMotConfig conf = slamMotConfigFor(PipelineMethod::kConf);
  EXPECT_DOUBLE_EQ(defaults.methods.at(0).config.tracker.confidence.beta,
                   conf.tracker.confidence.beta);
  EXPECT_DOUBLE_EQ(report(defaults, 0), conf.tracker.classes.car.report_min_mean_confidence);
  EXPECT_DOUBLE_EQ(report(defaults, 1), 0.0);  // fg3dmot's own: no report rule
  EXPECT_DOUBLE_EQ(defaults.methods.at(0).config.odometry.voxel_size_m, 0.9);  // other blocks kept
  EXPECT_EQ(defaults.core.tracker.recordedText(), "");
  o.sets = {"tracker.beta=30"};  // --set still applies on top
  EXPECT_DOUBLE_EQ(resolveRun(o).methods.at(0).config.tracker.confidence.beta, 30.0);
}

TEST(CoreSettings, StudiesCheckCoreKeysOnLoading) {
  const Study ok = parseStudy(
      "scenario: x\nmethods: conf\naxes:\n  - {name: beta, set: tracker.beta, values: [5, 20]}\n"
      "fixed: {joint.window_keyframes: 9}\n",
      "mem.yaml");
  ASSERT_EQ(ok.axes.size(), 1u);
  EXPECT_EQ(ok.axes[0].set_key, "tracker.beta");
  EXPECT_EQ(ok.fixed.front(), "joint.window_keyframes=9");
  const std::string typo = errorOf([] {
    parseStudy("scenario: x\naxes:\n  - {name: b, set: tracker.betta, values: [5]}\n", "mem.yaml");
  });
  EXPECT_NE(typo.find("mem.yaml"), std::string::npos) << typo;
  EXPECT_NE(typo.find("tracker.betta"), std::string::npos) << typo;
  EXPECT_NE(errorOf([] {
              parseStudy("scenario: x\nfixed: {tracker.alpha: 3}\n", "m");
            }).find("tracker.alpha"),
            std::string::npos);
  const Study beta =
      loadStudy((slammot::test::sourceDir() / "scenarios" / "studies" / "beta.yaml").string());
  ASSERT_EQ(beta.axes.size(), 1u);
  EXPECT_EQ(beta.axes[0].values.size(), 5u);
  EXPECT_EQ(beta.methods, "conf,conf-pred");
  EXPECT_EQ(beta.fixed_flags, std::vector<std::string>{"--gt-ego"});
}

TEST(CoreSettings, ClassModelsTakeTopLevelKeysForEveryClassAndClassKeysForOne) {
  const SlamMotConfig c = applied(
      "confirm_hits: 4\nclasses: {pedestrian: {confirm_hits: 2, process_noise: "
      "{sigma_xy_m_per_sqrt_s: 0.9}}}\nclasses.cyclist.detection_noise.sigma_z_m: 0.3\n");
  EXPECT_EQ(c.tracker.classes.car.confirm_hits, 4);
  EXPECT_EQ(c.tracker.classes.cyclist.confirm_hits, 4);
  EXPECT_EQ(c.tracker.classes.pedestrian.confirm_hits, 2);
  EXPECT_DOUBLE_EQ(c.tracker.classes.pedestrian.process_noise.sigma_xy_m_per_sqrt_s, 0.9);
  EXPECT_DOUBLE_EQ(c.tracker.classes.cyclist.detection_noise.sigma_z_m, 0.3);
  EXPECT_DOUBLE_EQ(
      c.tracker.classes.car.detection_noise.sigma_z_m,
      slamMotConfigFor(PipelineMethod::kConf).tracker.classes.car.detection_noise.sigma_z_m);
  EXPECT_EQ(&c.tracker.model(ObjectClass::kVan), &c.tracker.classes.car);
  EXPECT_EQ(&c.tracker.model(ObjectClass::kBicycle), &c.tracker.classes.cyclist);
  const std::string typo = errorOf([] { applied("classes.pedestrain.confirm_hits: 2\n"); });
  EXPECT_NE(typo.find("did you mean 'tracker.classes.pedestrian.confirm_hits'"), std::string::npos)
      << typo;
  const std::string range = errorOf([] { applied("classes.cyclist.confirm_hits: 0\n"); });
  EXPECT_NE(range.find("tracker.classes.cyclist.confirm_hits"), std::string::npos) << range;
}

}  // namespace
}  // namespace slammot::driver
