// report.html from a synthetic run: with matplotlib (the plots exist and are referenced) and
// without Python (the tables-only fallback with a warning).

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "driver/report/report.hpp"
#include "driver/run/run_outputs.hpp"
#include "driver_test_stream.hpp"

namespace slammot::driver {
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
  for (const char* png :
       {"bev.png", "timeline_conf.png", "timeline_ab3dmot.png", "ego_error.png", "id_recovery.png",
        "timing.png", "object_errors_conf.png", "object_errors_ab3dmot.png"}) {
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

// kitti and eval share the run's mechanism: without Python, their terminal table as the page.
TEST(Report, KittiAndEvalFallBackToTheirTable) {
  const auto dir = test::freshTempDir("report_fallback_tables");
  setenv("SLAMMOT_PYTHON", "/nonexistent/python3", 1);
  const ReportOutcome k = writeKittiReport(dir, "method <conf> MOTA 0.75\n");
  const std::string kitti_html = readFile(dir / "report.html");
  const ReportOutcome e = writeEvalReport(dir, "class car MOTA 0.5\n");
  unsetenv("SLAMMOT_PYTHON");
  EXPECT_FALSE(k.with_plots);
  EXPECT_NE(k.warning.find("/nonexistent/python3"), std::string::npos);
  EXPECT_NE(kitti_html.find("method &lt;conf&gt; MOTA 0.75"), std::string::npos);
  EXPECT_NE(kitti_html.find("results.json"), std::string::npos);
  EXPECT_FALSE(e.with_plots);
  const std::string eval_html = readFile(dir / "report.html");
  EXPECT_NE(eval_html.find("class car MOTA 0.5"), std::string::npos);
  EXPECT_NE(eval_html.find("eval.json"), std::string::npos);
}

// The script failing (here: no eval.json to read) is reported, not silent, and still leaves a page.
TEST(Report, AFailingScriptIsAWarningAndAFallbackPage) {
  if (access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3";
  const auto dir = test::freshTempDir("report_failing_script");
  const ReportOutcome r = writeEvalReport(dir, "the table\n");
  EXPECT_FALSE(r.with_plots);
  EXPECT_NE(r.warning.find("report.py failed"), std::string::npos) << r.warning;
  EXPECT_NE(readFile(dir / "report.log").find("eval.json is missing"), std::string::npos);
  EXPECT_NE(readFile(dir / "report.html").find("the table"), std::string::npos);
}

}  // namespace
}  // namespace slammot::driver
