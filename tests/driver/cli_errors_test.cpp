// The `slammot` binary's error paths: unknown method, unknown flag, missing scenario or study,
// merge of a missing folder. Each must exit non-zero with a message naming the culprit.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "driver_test_stream.hpp"

namespace {

struct CliResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

CliResult runCli(const std::string& args) {
  const std::string cmd = std::string(SLAMMOT_CLI_PATH) + " " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(Cli, UnknownMethodExitsTwoAndNamesIt) {
  const auto r = runCli("run smoke --method kalman --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown method 'kalman'"), std::string::npos) << r.output;
}

TEST(Cli, UnknownFlagIsRejected) {
  const auto r = runCli("run smoke --bogus-flag");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bogus-flag"), std::string::npos) << r.output;
}

TEST(Cli, MissingScenarioIsNamed) {
  const auto r = runCli("run /nonexistent/scenario.yaml --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/scenario.yaml"), std::string::npos) << r.output;
}

TEST(Cli, BadSetOverrideIsNamed) {
  const auto r = runCli("run smoke --set sumo.seed=1 --quiet");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sumo"), std::string::npos) << r.output;
}

TEST(Cli, UnknownCoreKeyExitsTwoBeforeRunning) {
  const auto dir = std::filesystem::temp_directory_path() / "slammot_cli_betta";
  std::filesystem::remove_all(dir);
  const auto r = runCli("run smoke --method conf --frames 3 --gt-ego --quiet --no-report --out " +
                        dir.string() + " --set tracker.betta=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("tracker.betta"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir));  // nothing was written
  const auto k =
      runCli("kitti --root /nonexistent --detections /nonexistent --quiet --set tracker.betta=1");
  EXPECT_NE(k.exit_code, 0) << k.output;
  EXPECT_NE(k.output.find("tracker.betta"), std::string::npos) << k.output;
}

TEST(Cli, SweepErrors) {
  const auto missing = runCli("sweep /nonexistent/study.yaml");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/study.yaml"), std::string::npos);
  const auto merge = runCli("sweep --merge /nonexistent/sweep");
  EXPECT_EQ(merge.exit_code, 1) << merge.output;
  EXPECT_NE(merge.output.find("/nonexistent/sweep"), std::string::npos);
}

TEST(Cli, MergeWithAFailedJobExitsOneUnlessAllowPartial) {
  const auto dir = slammot::test::freshTempDir("slammot_cli_partial_merge");
  std::filesystem::create_directories(dir / "job-0001");  // never finished: no results.json
  const auto strict = runCli("sweep --merge " + dir.string() + " --no-report");
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("job-0001: not run"), std::string::npos) << strict.output;
  const auto partial = runCli("sweep --merge " + dir.string() + " --no-report --allow-partial");
  EXPECT_EQ(partial.exit_code, 0) << partial.output;
  EXPECT_NE(partial.output.find("warning"), std::string::npos) << partial.output;
}

TEST(Cli, CheckUsageErrorsExitTwo) {
  const auto none = runCli("check");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("--all"), std::string::npos) << none.output;
  const auto missing = runCli("check /nonexistent/scenario.yaml");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/scenario.yaml"), std::string::npos) << missing.output;
  // A scenario without an expected: block has nothing to check: an error, not a pass.
  const auto dir = slammot::test::freshTempDir("slammot_cli_check_noexpected");
  const auto src = std::filesystem::path(SLAMMOT_SOURCE_DIR) / "scenarios" / "smoke";
  for (const auto& e : std::filesystem::directory_iterator(src))
    std::filesystem::copy_file(e.path(), dir / e.path().filename());
  std::string yaml;
  {
    std::ifstream in(dir / "scenario.yaml");
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("expected:", 0) == 0) break;
      yaml += line + "\n";
    }
  }
  std::ofstream(dir / "scenario.yaml") << yaml;
  const auto bare =
      runCli("check " + (dir / "scenario.yaml").string() + " --out " + (dir / "runs").string());
  EXPECT_EQ(bare.exit_code, 2) << bare.output;
  EXPECT_NE(bare.output.find("no expected: block"), std::string::npos) << bare.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "runs")) << "nothing ran";
}

TEST(Cli, HelpListsTheFlags) {
  const auto r = runCli("run --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--method", "--seed", "--out", "--frames", "--set", "--gap-length"})
    EXPECT_NE(r.output.find(flag), std::string::npos) << flag;
}

}  // namespace
