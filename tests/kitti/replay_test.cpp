#include "driver/replay/kitti_replay.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "driver/replay/kitti_command.hpp"
#include "driver/replay/kitti_replay_report.hpp"
#include "driver/run/method_names.hpp"
#include "eval/kitti/poses.hpp"
#include "replay_test_util.hpp"

namespace slammot::driver {
namespace {

struct SyntheticRoot {
  test::TempDir dir{"replay"};
  std::filesystem::path root = dir.path() / "kitti";
  std::filesystem::path dets = dir.path() / "dets";
  SyntheticRoot() {
    test::writeSyntheticSequence(root, dets, "0000", 40, true, true);
    test::writeSyntheticSequence(root, dets, "0001", 10, false, false);
    // 0001 has no labelled object, so only a seqmap can give its length.
    test::writeText(dir.path() / "seqmap", "0000 empty 000000 000039\n0001 empty 000000 000009\n");
  }
  KittiReplayConfig config(const std::vector<std::string>& methods) const {
    KittiReplayConfig c;
    c.inputs.root = root;
    c.inputs.detections = dets;
    c.inputs.seqmap = dir.path() / "seqmap";
    std::string selection;
    for (const auto& m : methods) selection += (selection.empty() ? "" : ",") + m;
    c.methods = resolveMethods(parseMethodSelection(selection), {}, "test");
    c.out = dir.path() / "out";
    c.progress = false;
    return c;
  }
};

TEST(KittiReplay, TrackingOnlyOnOracleDetectionsScoresHigh) {
  SyntheticRoot s;
  const KittiReplayConfig config = s.config({"ab3dmot", "conf"});
  std::ostringstream log;
  const KittiReplayResult result = runKittiReplay(config, log);
  EXPECT_FALSE(result.full_mode);
  EXPECT_NE(log.str().find("tracking-only"), std::string::npos) << log.str();
  EXPECT_NE(result.ego_source.find("oxts x1"), std::string::npos) << result.ego_source;
  EXPECT_NE(result.ego_source.find("none (sensor frame) x1"), std::string::npos);
  EXPECT_EQ(result.score_calibration, "identity");  // every raw score in [0, 1]
  ASSERT_EQ(result.sequences.size(), 2u);
  EXPECT_EQ(result.sequences[0].num_frames, 40);
  for (const auto& m : result.methods) {
    EXPECT_EQ(m.frames, 50);
    ASSERT_TRUE(std::filesystem::exists(m.data_dir / "0001.txt")) << m.method;
    EXPECT_EQ(std::filesystem::file_size(m.data_dir / "0001.txt"), 0u);  // one file even if empty
    EXPECT_EQ(eval::readKittiPoses(m.poses_dir / "0000.txt").size(), 40u);
  }
  ASSERT_TRUE(canEvaluateKittiReplay(config, result));
  KittiReplayReportConfig rc;
  rc.classes = {eval::KittiClass::kCar};
  rc.iou_thresholds = {0.5};
  const auto reports = evaluateKittiReplay(config, result, rc);
  ASSERT_EQ(reports.size(), 2u);
  for (const auto& r : reports) {
    ASSERT_EQ(r.reports.size(), 1u);
    EXPECT_GT(r.reports[0].devkit.mota, 0.85) << r.method;
    EXPECT_EQ(r.reports[0].devkit.idsw, 0) << r.method;
  }
  writeKittiReplayOutputs(config, result, reports);
  const auto json = nlohmann::json::parse(test::readText(config.out / "results.json"));
  EXPECT_EQ(json["mode"], "tracking-only");
  ASSERT_EQ(json["methods"].size(), 2u);
  EXPECT_EQ(json["methods"][0]["method"], "ab3dmot");
  EXPECT_GT(json["methods"][0]["mota"].get<double>(), 0.85);
  EXPECT_TRUE(json["methods"][0]["timing_ms"].contains("core_ms"));
}

TEST(KittiReplay, StatedCalibrationIsUsedAndBadInputIsNamed) {
  SyntheticRoot s;
  KittiReplayConfig config = s.config({"ab3dmot"});
  config.score_calibration = "sigmoid:2:0";
  std::ostringstream log;
  EXPECT_EQ(runKittiReplay(config, log).score_calibration, "sigmoid:2:0");

  config.mode = ReplayMode::kFull;  // no scans
  EXPECT_THROW(runKittiReplay(config, log), std::invalid_argument);
  config.mode = ReplayMode::kAuto;
  config.methods.clear();
  EXPECT_THROW(runKittiReplay(config, log), std::invalid_argument);
  EXPECT_THROW(parseMethodSelection("kalman"), std::invalid_argument);  // before the replay

  config.methods = s.config({"ab3dmot"}).methods;
  test::writeText(s.dir.path() / "seqmap7", "0000 empty 000000 000039\n0007 empty 000000 000009\n");
  config.inputs.seqmap = s.dir.path() / "seqmap7";
  try {
    runKittiReplay(config, log);
    ADD_FAILURE() << "missing sequence accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0007"), std::string::npos) << e.what();
  }
  // A corrupt detection line surfaces with its file, line and column.
  config.inputs.seqmap = s.dir.path() / "seqmap";
  test::writeText(s.dets / "Car/0001.txt", "0,2,1,1,2,2,0.5,1.5,1.8,4.2,0,1.7,x,0,0\n");
  try {
    runKittiReplay(config, log);
    ADD_FAILURE() << "corrupt detections accepted";
  } catch (const eval::KittiParseError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("Car/0001.txt"), std::string::npos) << e.what();
  }
}

TEST(KittiReplay, CommandReportsErrorsWithExitCode) {
  KittiCommandOptions o;
  o.root = "/nonexistent/kitti";
  o.detections = "/nonexistent/dets";
  o.quiet = true;
  std::ostringstream out, err;
  EXPECT_EQ(kittiCommand(o, out, err), 1);
  EXPECT_NE(err.str().find("/nonexistent/kitti"), std::string::npos) << err.str();
  o.methods = "bogus";
  err.str("");
  EXPECT_EQ(kittiCommand(o, out, err), 2);  // a usage error (README "Exit codes")
  EXPECT_NE(err.str().find("bogus"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace slammot::driver
