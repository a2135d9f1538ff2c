#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "driver/run/method_runner.hpp"
#include "driver/run/results_json.hpp"
#include "driver/run/run_loop.hpp"
#include "driver/run/run_outputs.hpp"
#include "driver/run/run_tables.hpp"
#include "driver_test_stream.hpp"
#include "eval/run_paths.hpp"

namespace slammot::driver {
namespace {

std::string header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

std::size_t rows(const std::string& csv) {
  return static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RunTables, ColumnsOfEveryTable) {
  const auto run = test::runSynthetic({"conf", "ab3dmot"});
  const auto tables = runTables(run.record, run.evaluation);
  const std::map<std::string, std::string> expected{
      {"metrics.csv",
       "method,mota,motp,hota,deta,assa,idsw,frag,recall,precision,ate_rmse,ate_mean,id_recovery,"
       "odometry_ms,association_ms,solve_ms,core_ms,sim_ms"},
      {"id_recovery.csv", "method,gap_frames,gaps,recovered"},
      {"ego_error.csv",
       "method,frame,stamp_s,gt_x,gt_y,gt_z,gt_yaw,est_x,est_y,est_z,est_yaw,trans_err_m,"
       "yaw_err_rad"},
      {"tracks.csv",
       "method,frame,stamp_s,track_id,class,x,y,z,length,width,height,yaw,speed_mps,confidence,"
       "updated"},
      {"gt_objects.csv",
       "frame,stamp_s,gt_id,class,x,y,z,length,width,height,yaw,points,visible_fraction,detected,"
       "ignored"},
      {"id_timeline.csv", "method,frame,gt_id,track_id,detected"},
      {"timing.csv", "method,frame,odometry_ms,association_ms,solve_ms,core_ms,sim_ms"},
      {"object_errors.csv",
       "method,gt_id,track_id,gt_frames,tracked_frames,longitudinal_rmse_m,lateral_rmse_m,"
       "yaw_rmse_rad"},
      {"object_error_frames.csv",
       "method,frame,stamp_s,gt_id,track_id,longitudinal_err_m,lateral_err_m,yaw_err_rad"}};
  ASSERT_EQ(tables.size(), expected.size());
  for (const auto& [name, head] : expected) {
    ASSERT_TRUE(tables.count(name)) << name;
    EXPECT_EQ(header(tables.at(name)), head) << name;
  }
  EXPECT_EQ(rows(tables.at("metrics.csv")), 2u);
  EXPECT_EQ(rows(tables.at("ego_error.csv")), 2u * 40u);
  EXPECT_EQ(rows(tables.at("gt_objects.csv")), 2u * 40u);
  EXPECT_EQ(rows(tables.at("id_timeline.csv")), 2u * 2u * 40u);
  EXPECT_EQ(rows(tables.at("timing.csv")), 2u * 40u);
  EXPECT_EQ(rows(tables.at("object_errors.csv")), 2u * 2u);
  // One row per frame an object is matched to its majority track: what the RMSEs average.
  std::size_t tracked = 0;
  for (const auto& m : run.evaluation.methods)
    for (const auto& o : m.object_errors) tracked += static_cast<std::size_t>(o.tracked_frames);
  EXPECT_GT(tracked, 0u);
  EXPECT_EQ(rows(tables.at("object_error_frames.csv")), tracked);
}

TEST(RunEvaluation, ScoresTheSyntheticStream) {
  const auto run = test::runSynthetic({"conf", "ab3dmot"});
  ASSERT_EQ(run.evaluation.methods.size(), 2u);
  // The detection stream has exactly one gap of 4 frames (car 1), whatever the method.
  for (const auto& m : run.evaluation.methods) {
    EXPECT_EQ(m.scores.id_recovery_gaps.size(), 1u) << m.scores.method;
    EXPECT_EQ(m.scores.id_recovery_gaps.count(4), 1u) << m.scores.method;
    EXPECT_NEAR(m.scores.ate_rmse, 0.0, 1e-9) << "ground-truth poses: no ego error";
    EXPECT_GT(m.scores.recall, 0.7) << m.scores.method;
  }
  const auto& conf = run.evaluation.methods[0].scores;
  EXPECT_EQ(conf.method, "conf");
  EXPECT_DOUBLE_EQ(conf.id_recovery.at(4), 1.0) << "conf keeps tracks through 12 missed frames";
  EXPECT_EQ(conf.idsw, 0);
  EXPECT_GT(conf.mota, 0.7);
  EXPECT_GT(conf.hota, 0.5);
  // Car 1 is marked undetected in exactly the gap frames.
  int missed = 0;
  for (std::size_t f = 0; f < run.evaluation.detected.size(); ++f)
    missed +=
        std::count(run.evaluation.detected[f].begin(), run.evaluation.detected[f].end(), 1) == 0;
  EXPECT_EQ(missed, 4);
}

TEST(RunLoop, MethodsSideBySideGiveTheSameTracksAsOneAfterAnother) {
  const std::vector<std::string> methods{"conf", "fg3dmot", "ab3dmot", "separate"};
  const auto parallel = test::runSynthetic(methods, {}, true);
  const auto sequential = test::runSynthetic(methods, {}, false);
  EXPECT_EQ(runTables(parallel.record, parallel.evaluation).at("tracks.csv"),
            runTables(sequential.record, sequential.evaluation).at("tracks.csv"));
}

// tracker.output_lag_frames: a lag of 3 reports both cars from their first detection (online,
// conf's confirmation hides frames 0-1) and car 1 through the part of its 4-frame gap (15-18)
// whose end lies within the lag; the frame count and the other frames stay as online.
TEST(RunLoop, OutputLagReportsTracksFromTheirFirstFrameAndThroughABridgedGap) {
  auto run = [](int lag) {
    VectorFrameSource source(test::syntheticStream());
    std::vector<std::unique_ptr<MethodRunner>> runners;
    MethodSetup setup{PipelineMethod::kConf, slamMotConfigFor(PipelineMethod::kConf)};
    setup.config.tracker.lifecycle.output_lag_frames = lag;
    runners.push_back(makeMethodRunner(setup, true));
    auto poses = makeGroundTruthPoseStage();
    return runLockstep(source, poses.get(), runners, 0).methods[0].tracks;
  };
  const auto online = run(0), lagged = run(3);
  ASSERT_EQ(online.size(), 40u);
  ASSERT_EQ(lagged.size(), 40u);
  EXPECT_TRUE(online[0].empty());
  EXPECT_EQ(lagged[0].size(), 2u) << "both cars from frame 0";
  EXPECT_EQ(online[17].size(), 1u) << "car 1's third and fourth missed frames are hidden online";
  for (std::size_t f = 16; f <= 18; ++f)
    EXPECT_EQ(lagged[f].size(), 2u) << f << ": the detection at 19 is within the lag";
  EXPECT_EQ(lagged[15].size(), 1u) << "decided at 18, while car 1 was still lost";
  for (std::size_t f = 0; f < 40; ++f) {
    if (f != 15) {
      EXPECT_GE(lagged[f].size(), online[f].size()) << f;
    }
  }
  EXPECT_EQ(lagged[30].size(), online[30].size());
}

TEST(RunLoop, StopsAfterMaxFramesAndNamesAFailingFrame) {
  VectorFrameSource source(test::syntheticStream());
  std::vector<std::unique_ptr<MethodRunner>> runners;
  runners.push_back(makeMethodRunner("ab3dmot", true));
  auto poses = makeGroundTruthPoseStage();
  EXPECT_EQ(runLockstep(source, poses.get(), runners, 7).frameCount(), 7u);
  EXPECT_THROW(runLockstep(source, nullptr, runners, 0), std::invalid_argument);
  // A repeated stamp is invalid input for the pipeline: the error names the frame.
  auto frames = test::syntheticStream();
  frames[5].frame.stamp_s = frames[4].frame.stamp_s;
  VectorFrameSource bad(frames);
  std::vector<std::unique_ptr<MethodRunner>> fresh;
  fresh.push_back(makeMethodRunner("conf", true));
  try {
    runLockstep(bad, poses.get(), fresh, 0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("frame 5: ", 0), 0u) << e.what();
  }
}

TEST(RunOutputs, WritesResultsJsonAndTables) {
  const auto dir = test::freshTempDir("outputs");
  const auto run = test::runSynthetic({"separate"});
  const auto written = writeRunOutputs(dir, run.record, run.evaluation);
  EXPECT_EQ(written.back(), "results.json");
  for (const auto& f : written) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const RunResults back = readRunResults((dir / "results.json").string());
  EXPECT_EQ(back.scenario, "synthetic");
  ASSERT_EQ(back.methods.size(), 1u);
  EXPECT_EQ(back.methods[0].method, "separate");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << "no temporary file left behind";
}

TEST(AtomicWrite, FailureKeepsTheOldFile) {
  const auto dir = test::freshTempDir("atomic");
  eval::writeFileAtomic(dir / "results.json", "old\n");
  // A directory where the temporary file must go makes the write fail (works as root too).
  std::filesystem::create_directories(dir / "results.json.tmp");
  EXPECT_THROW(eval::writeFileAtomic(dir / "results.json", "new\n"), std::runtime_error);
  EXPECT_EQ(readFile(dir / "results.json"), "old\n");
}

TEST(AtomicWrite, FailingTableLeavesThePreviousResultsJson) {
  const auto dir = test::freshTempDir("atomic_run");
  eval::writeFileAtomic(dir / "results.json", "previous\n");
  std::filesystem::create_directories(dir / "tracks.csv.tmp");
  const auto run = test::runSynthetic({"ab3dmot"});
  EXPECT_THROW(writeRunOutputs(dir, run.record, run.evaluation), std::runtime_error);
  EXPECT_EQ(readFile(dir / "results.json"), "previous\n");
}

}  // namespace
}  // namespace slammot::driver
