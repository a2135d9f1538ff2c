// `slammot check` end to end through the binary on the smoke scenario: the committed figures pass;
// a copy whose bound is tightened past the measured value fails with exit 1 and a failing
// testcase in the JUnit XML.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "driver_test_stream.hpp"

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int check(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string(SLAMMOT_CLI_PATH) + " check " + args + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/// scenarios/smoke copied into `dir` with its expected block replaced by `expected`.
fs::path smokeCopy(const fs::path& dir, const std::string& expected) {
  const fs::path src = fs::path(SLAMMOT_SOURCE_DIR) / "scenarios" / "smoke";
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(src))
    fs::copy_file(e.path(), dir / e.path().filename());
  std::string yaml = readText(src / "scenario.yaml");
  const auto begin = yaml.find("\nexpected:");
  const auto end = yaml.find("# END expected");
  EXPECT_NE(begin, std::string::npos);
  yaml = yaml.substr(0, begin + 1) + expected + yaml.substr(end);
  std::ofstream(dir / "scenario.yaml") << yaml;
  return dir / "scenario.yaml";
}

TEST(CheckCommand, CommittedSmokeFiguresPass) {
  const auto dir = slammot::test::freshTempDir("slammot_check_smoke");
  const int rc = check(
      "smoke --quiet --junit " + (dir / "out.xml").string() + " --out " + (dir / "runs").string(),
      dir / "log.txt");
  EXPECT_EQ(rc, 0) << readText(dir / "log.txt");
  const std::string xml = readText(dir / "out.xml");
  EXPECT_NE(xml.find("<testsuite name=\"smoke\" tests=\"20\" failures=\"0\" errors=\"0\""),
            std::string::npos)
      << xml;  // 5 methods x 4 bounds
}

TEST(CheckCommand, BoundTightenedPastTheMeasuredValueFails) {
  const auto dir = slammot::test::freshTempDir("slammot_check_tight");
  const fs::path loose = smokeCopy(
      dir / "loose", "expected:\n  frames: 20\n  conf: {mota_min: 0.0, idsw_max: 1000}\n");
  ASSERT_EQ(check(loose.string() + " --junit " + (dir / "loose.xml").string() + " --out " +
                      (dir / "runs_loose").string(),
                  dir / "loose.log"),
            0)
      << readText(dir / "loose.log");
  EXPECT_NE(readText(dir / "loose.log").find("PASS  smoke / conf: MOTA"), std::string::npos);
  std::ifstream results(dir / "runs_loose" / "smoke" / "results.json");
  const double mota = nlohmann::json::parse(results).at("methods").at(0).at("mota").get<double>();
  ASSERT_GT(mota, 0.3) << "smoke's first 20 frames track well";

  char bound[128];
  std::snprintf(bound, sizeof(bound),
                "expected:\n  frames: 20\n  conf: {mota_min: %.4f, idsw_max: 1000}\n", mota + 0.01);
  const fs::path tight = smokeCopy(dir / "tight", bound);
  const fs::path xml_path = dir / "tight.xml";
  EXPECT_EQ(check(tight.string() + " --junit " + xml_path.string() + " --out " +
                      (dir / "runs_tight").string(),
                  dir / "tight.log"),
            1)
      << readText(dir / "tight.log");
  EXPECT_NE(readText(dir / "tight.log").find("FAIL  smoke / conf: MOTA"), std::string::npos)
      << readText(dir / "tight.log");
  const std::string xml = readText(xml_path);
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"smoke.conf\" name=\"mota_min\">\n      <failure "
                     "message=\"smoke / conf: MOTA"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"smoke.conf\" name=\"idsw_max\">\n      <system-out>"),
            std::string::npos)
      << "the other bound still passes: " << xml;
}

}  // namespace
