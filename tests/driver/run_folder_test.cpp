// The --out lifecycle: a non-empty folder is refused unless --force, which clears only run
// folders of ours; a failed run leaves no empty folder behind; sweep job files survive.

#include "driver/run/run_folder.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "kitti/kitti_test_util.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "x\n";
}

TEST(RunFolder, MissingOrEmptyIsClaimedAndMarked) {
  test::TempDir tmp("run_folder");
  const fs::path dir = tmp.path() / "a" / "b";
  {
    RunFolder f(dir, false, "run");
    EXPECT_TRUE(fs::exists(dir / kRunFolderMarker));
    touch(dir / "results.json");
    f.complete();
  }
  EXPECT_TRUE(fs::exists(dir / "results.json"));
  fs::create_directories(tmp.path() / "empty");
  EXPECT_NO_THROW(checkRunFolder(tmp.path() / "empty", false, "run"));
}

TEST(RunFolder, NonEmptyIsRefusedUnlessForcedAndOurs) {
  test::TempDir tmp("run_folder");
  const fs::path run = tmp.path() / "run";
  touch(run / "results.json");
  touch(run / "conf" / "data" / "0001.txt");
  try {
    checkRunFolder(run, false, "kitti");
    ADD_FAILURE() << "non-empty --out accepted";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("is not empty"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  {
    RunFolder f(run, true, "kitti");
    EXPECT_FALSE(fs::exists(run / "results.json"));
    EXPECT_FALSE(fs::exists(run / "conf"));
    f.complete();
  }
  const fs::path foreign = tmp.path() / "home";
  touch(foreign / "thesis.tex");
  EXPECT_THROW(checkRunFolder(foreign, true, "run"), RunFolderError);
  EXPECT_THROW(RunFolder(foreign, true, "run"), RunFolderError);
  EXPECT_TRUE(fs::exists(foreign / "thesis.tex"));  // never cleared
  touch(tmp.path() / "file");
  EXPECT_THROW(checkRunFolder(tmp.path() / "file", true, "run"), RunFolderError);
}

TEST(RunFolder, SweepJobFilesAreNotAPreviousRun) {
  test::TempDir tmp("run_folder");
  const fs::path job = tmp.path() / "job-0001";
  touch(job / "job.json");
  touch(job / "log.txt");
  EXPECT_NO_THROW(checkRunFolder(job, false, "run"));
  touch(job / "results.json");
  { RunFolder f(job, true, "run"); }  // forced, then failed: job files stay
  EXPECT_TRUE(fs::exists(job / "job.json"));
  EXPECT_TRUE(fs::exists(job / "log.txt"));
  EXPECT_FALSE(fs::exists(job / "results.json"));
  EXPECT_FALSE(fs::exists(job / kRunFolderMarker));
}

TEST(RunFolder, AFailedRunLeavesNoEmptyFolder) {
  test::TempDir tmp("run_folder");
  const fs::path dir = tmp.path() / "runs" / "kitti-1";
  { RunFolder f(dir, false, "kitti"); }
  EXPECT_FALSE(fs::exists(tmp.path() / "runs"));
  {
    RunFolder f(dir, false, "kitti");
    touch(dir / "conf" / "data" / "0001.txt");
  }
  EXPECT_TRUE(fs::exists(dir / kRunFolderMarker));  // partial output stays, clearable later
  EXPECT_NO_THROW(RunFolder(dir, true, "kitti"));
}

TEST(RunFolder, MarkerSaysRunningUntilCompleteAndFailedAfterAFailure) {
  test::TempDir tmp("run_folder");
  const fs::path dir = tmp.path() / "run";
  {
    RunFolder f(dir, false, "run");
    touch(dir / "results.json");
    EXPECT_EQ(runFolderStatus(dir).status, "running");
    EXPECT_FALSE(runFolderStatus(dir / "sub").complete());  // found from a subfolder too
    EXPECT_THROW(requireCompleteFolder(dir, "--results"), IncompleteFolderError);
    f.complete();
  }
  EXPECT_EQ(runFolderStatus(dir).status, "complete");
  EXPECT_EQ(runFolderStatus(dir).command, "run");
  EXPECT_NO_THROW(requireCompleteFolder(dir, "--results"));
  {
    RunFolder f(dir, true, "run");
    touch(dir / "results.json");
    touch(dir / "static_map.pcd.tmp");
    touch(dir / "conf" / "poses" / "0001.txt.tmp");
  }  // destroyed without complete(): a failure
  EXPECT_EQ(runFolderStatus(dir).status, "failed");
  EXPECT_FALSE(fs::exists(dir / "static_map.pcd.tmp"));
  EXPECT_FALSE(fs::exists(dir / "conf" / "poses" / "0001.txt.tmp"));
  try {
    requireCompleteFolder(dir, "--results");
    ADD_FAILURE() << "no throw";
  } catch (const IncompleteFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("the slammot run failed"), std::string::npos) << e.what();
  }
}

TEST(RunFolder, AsIsClaimKeepsFilesAndForeignFoldersPass) {
  test::TempDir tmp("run_folder");
  const fs::path dir = tmp.path() / "data";
  touch(dir / "label_02" / "0000.txt");
  EXPECT_FALSE(runFolderStatus(dir).has_marker);
  EXPECT_NO_THROW(requireCompleteFolder(dir / "label_02", "--gt"));  // not ours: no verdict
  {
    RunFolder f(dir, false, "export", FolderClaim::kAsIs);
    EXPECT_TRUE(fs::exists(dir / "label_02" / "0000.txt"));
  }
  EXPECT_EQ(runFolderStatus(dir / "label_02").status, "failed");
  std::ofstream(dir / kRunFolderMarker) << "slammot run run folder (--force may clear it)\n";
  EXPECT_EQ(runFolderStatus(dir).status, "unknown");  // a marker of a slammot before the status
  EXPECT_THROW(requireCompleteFolder(dir, "--gt"), IncompleteFolderError);
}

}  // namespace
}  // namespace slammot::driver
