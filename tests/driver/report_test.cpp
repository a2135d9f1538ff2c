// report.html from a synthetic run: with matplotlib (the plots exist and are referenced) and
// without Python (the tables-only fallback with a warning).

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "driver_test_stream.hpp"
#include "eval/report/report.hpp"
#include "eval/run/run_outputs.hpp"

namespace slammot::eval {
namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Report, RendersPlotsFromTheRunCsvFiles) {
  if (access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3";
  const auto dir = test::freshTempDir("report");
  const auto run = test::runSynthetic({"conf", "ab3dmot"});
  writeRunOutputs(dir, run.record, run.evaluation);
  const ReportOutcome r = writeRunReport(dir, runResults(run.record, run.evaluation));
  ASSERT_TRUE(r.with_plots) << r.warning << "\n" << readFile(dir / "report.log");
  const std::string html = readFile(dir / "report.html");
  for (const char* png : {"bev.png", "timeline_conf.png", "timeline_ab3dmot.png", "ego_error.png",
                          "id_recovery.png", "timing.png"}) {
    EXPECT_TRUE(std::filesystem::file_size(dir / png) > 1000) << png;
    EXPECT_NE(html.find(png), std::string::npos) << png;
  }
  EXPECT_NE(html.find("<td>conf</td>"), std::string::npos);
}

TEST(Report, FallsBackToTablesWithoutPython) {
  const auto dir = test::freshTempDir("report_fallback");
  const auto run = test::runSynthetic({"ab3dmot"});
  writeRunOutputs(dir, run.record, run.evaluation);
  setenv("SLAMMOT_PYTHON", "/nonexistent/python3", 1);
  const ReportOutcome r = writeRunReport(dir, runResults(run.record, run.evaluation));
  unsetenv("SLAMMOT_PYTHON");
  EXPECT_FALSE(r.with_plots);
  EXPECT_NE(r.warning.find("/nonexistent/python3"), std::string::npos);
  const std::string html = readFile(dir / "report.html");
  EXPECT_NE(html.find("Plots omitted"), std::string::npos);
  EXPECT_NE(html.find("ab3dmot"), std::string::npos);
}

}  // namespace
}  // namespace slammot::eval
