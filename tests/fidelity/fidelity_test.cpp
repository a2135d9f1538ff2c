// `slammot fidelity` on the roundabout scenario (60 frames) against two shared KITTI sequences: the
// table and fidelity.json have every row and class, verdicts follow the tolerance rule, and two
// runs agree bit for bit. The transfer mode's Kendall tau on small results.json files.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "driver/export/kitti_export.hpp"
#include "driver/fidelity/fidelity_command.hpp"
#include "test_paths.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("slammot-fidelity-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

FidelityOptions shortRun(const fs::path& out) {
  FidelityOptions o;
  o.kitti_root = test::kittiDir();
  o.profile = "pointrcnn";
  o.scenarios = {"roundabout"};  // cars in the camera's view from the first frames
  o.frames = 60;
  o.out_dir = out;
  o.seqmap = out.parent_path() / "slammot-fidelity-test.seqmap";
  std::ofstream(o.seqmap) << "0001 empty 000000 000120\n0006 empty 000000 000120\n";
  return o;
}

nlohmann::json runShort(const std::string& name, std::string* table = nullptr) {
  const fs::path out = tempDir(name);
  std::ostringstream text, log;
  EXPECT_EQ(fidelityCommand(shortRun(out), text, log), 0);
  if (table) *table = text.str();
  return nlohmann::json::parse(slurp(out / "fidelity.json"));
}

TEST(Fidelity, TableAndJsonHaveEveryClassRowAndAComputedVerdict) {
  SLAMMOT_REQUIRE_KITTI();
  std::string table;
  const nlohmann::json doc = runShort("a", &table);
  EXPECT_EQ(doc["schema_version"], 1);
  EXPECT_EQ(doc["basis"], "measured");
  EXPECT_EQ(doc["real"]["sequences"], nlohmann::json::array({"0001", "0006"}));
  ASSERT_EQ(doc["classes"].size(), 3u);
  for (const auto& c : doc["classes"]) {
    EXPECT_NE(table.find("### " + c["class"].get<std::string>()), std::string::npos);
    ASSERT_GE(c["rows"].size(), 30u);
    int judged = 0;
    for (const auto& r : c["rows"]) {
      const std::string v = r["verdict"];
      ASSERT_TRUE(v == "pass" || v == "fail" || v == "no data" || v == "too few") << r.dump();
      EXPECT_NE(table.find("| " + r["label"].get<std::string>() + " |"), std::string::npos);
      if (v == "no data" || v == "too few") continue;
      ++judged;
      const double d = std::abs(r["emulator"].get<double>() - r["real"].get<double>());
      EXPECT_EQ(v == "pass", d <= r["tolerance"].get<double>()) << r.dump();
      EXPECT_GE(r["tolerance"].get<double>(), 0.0);
    }
    EXPECT_EQ(c["rows_judged"], judged);
  }
  // The scans are gone once read (GBs for the suite); the rest of the export stays.
  const fs::path emulator = fs::temp_directory_path() / "slammot-fidelity-test-a" / "emulator";
  EXPECT_FALSE(fs::exists(emulator / "velodyne"));
  EXPECT_FALSE(fs::exists(emulator / "velodyne_point_times"));
  EXPECT_TRUE(fs::exists(emulator / "label_02"));
  const auto& car = doc["classes"][0];
  EXPECT_EQ(car["class"], "Car");
  EXPECT_EQ(car["status"], "ok");
  EXPECT_GE(car["rows_judged"].get<int>(), 20);  // recall, scores, errors are all measured
  EXPECT_TRUE(fs::exists(fs::temp_directory_path() / "slammot-fidelity-test-a" / "report.html"));
  EXPECT_NE(table.find("Overall: "), std::string::npos);
}

TEST(Fidelity, TwoRunsGiveTheSameStatisticsAndVerdicts) {
  SLAMMOT_REQUIRE_KITTI();
  EXPECT_EQ(runShort("b")["classes"].dump(), runShort("c")["classes"].dump());
}

TEST(Fidelity, BadProfileAndMissingDataAreNamed) {
  FidelityOptions o = shortRun(tempDir("bad"));
  o.profile = "yolo";
  std::ostringstream text, log;
  try {
    fidelityCommand(o, text, log);
    ADD_FAILURE() << "accepted profile yolo";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pointrcnn"), std::string::npos) << e.what();
  }
  o.profile = "pointrcnn";
  o.kitti_root = "/nonexistent/kitti";
  EXPECT_THROW(fidelityCommand(o, text, log), std::invalid_argument);
}

/// Highest raw score of an export's car detections (AB3DMOT layout: column 7).
double maxCarScore(const ExportOptions& e) {
  std::ostringstream log;
  exportKittiDataset(e, log);
  std::istringstream in(slurp(e.out_dir / "detections" / "Car" / "0000.txt"));
  double best = -1e9;
  for (std::string line; std::getline(in, line);) {
    std::istringstream f(line);
    std::string cell;
    for (int c = 0; c < 7 && std::getline(f, cell, ','); ++c)
      if (c == 6) best = std::max(best, std::stod(cell));
  }
  return best;
}

TEST(FidelityExport, ProfileAndSetOverrideTheScenariosDetector) {
  ExportOptions e;
  e.scenario = "roundabout";  // pointrcnn: unbounded logits
  e.frames = 5;
  e.out_dir = tempDir("export-pointrcnn");
  EXPECT_GT(maxCarScore(e), 1.0);
  e.profile = "pvrcnn";  // sigmoid scores
  e.out_dir = tempDir("export-pvrcnn");
  EXPECT_LE(maxCarScore(e), 1.0);
  e.detector_sets = {"detector.no_such_key=1"};
  EXPECT_THROW(maxCarScore(e), std::exception);
  e.detector_sets = {"tracker.beta=20"};
  EXPECT_THROW(maxCarScore(e), std::invalid_argument);
}

void writeResults(const fs::path& p, const nlohmann::json& methods) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << nlohmann::json{{"methods", methods}}.dump();
}

nlohmann::json simMethod(const std::string& name, double hota, double mota) {
  return {{"method", name}, {"hota", hota}, {"mota", mota}};
}

nlohmann::json kittiMethod(const std::string& name, double hota, double mota) {
  nlohmann::json e = {{"class", "car"},
                      {"iou_threshold", 0.25},
                      {"has_ground_truth", true},
                      {"combined", {{"hota", hota}, {"mota", mota}}}};
  return {{"method", name}, {"evaluations", nlohmann::json::array({e})}};
}

/// `fidelity --transfer` of these suite runs against the replay at `kitti`: transfer.json and
/// the printed table.
std::pair<nlohmann::json, std::string> runTransfer(const std::vector<fs::path>& suite,
                                                   const fs::path& kitti, const fs::path& out) {
  FidelityOptions o;
  o.transfer = true;
  o.suite_results = suite;
  o.kitti_results = kitti;
  o.out_dir = out;
  std::ostringstream text, log;
  EXPECT_EQ(fidelityCommand(o, text, log), 0) << log.str();
  return {nlohmann::json::parse(slurp(out / "transfer.json")), text.str()};
}

/// A replay ranking conf > fg3dmot > ab3dmot > conf-pred on both metrics.
void writeKittiReplay(const fs::path& dir) {
  writeResults(dir / "results.json",
               {kittiMethod("conf", .7, .9), kittiMethod("conf-pred", .6, .6),
                kittiMethod("fg3dmot", .65, .8), kittiMethod("ab3dmot", .62, .7)});
}

TEST(FidelityTransfer, KendallTauOfTheTwoRankings) {
  const fs::path d = tempDir("transfer");
  // Suite means: HOTA conf .70 > conf-pred .65 > fg3dmot .60 > ab3dmot .50 (two runs averaged).
  writeResults(d / "s1" / "results.json",
               {simMethod("conf", .75, .9), simMethod("conf-pred", .6, .8),
                simMethod("fg3dmot", .6, .7), simMethod("ab3dmot", .5, .6)});
  writeResults(d / "s2" / "results.json",
               {simMethod("conf", .65, .9), simMethod("conf-pred", .7, .8),
                simMethod("fg3dmot", .6, .7), simMethod("ab3dmot", .5, .6)});
  // KITTI: HOTA swaps conf-pred and fg3dmot (tau 2/3); MOTA is the suite's order reversed (-1).
  writeResults(d / "k" / "results.json",
               {kittiMethod("conf", .68, .1), kittiMethod("conf-pred", .64, .2),
                kittiMethod("fg3dmot", .66, .3), kittiMethod("ab3dmot", .60, .4)});
  const auto [doc, text] = runTransfer({d / "s1", d / "s2" / "results.json"}, d / "k", d / "out");
  EXPECT_EQ(doc["schema_version"], 1);
  for (const auto& e : doc["entries"]) {
    if (e["class"] != "car") {
      EXPECT_EQ(e["verdict"], "no data") << e.dump();  // no per-class figures in these runs
      continue;
    }
    if (e["metric"] == "hota") {
      EXPECT_NEAR(e["tau"].get<double>(), 2.0 / 3.0, 1e-12);
      EXPECT_EQ(e["verdict"], "pass");
    } else {
      EXPECT_NEAR(e["tau"].get<double>(), -1.0, 1e-12);
      EXPECT_EQ(e["verdict"], "fail");
    }
  }
  EXPECT_NE(text.find("| car | hota |"), std::string::npos) << text;
}

// A suite run whose tracker block is not the replay's ranks the trackers under other settings
// (the block reaches every method): the check names such runs and warns.
TEST(FidelityTransfer, SuiteRunsWithOtherTrackerSettingsThanTheReplayAreNamed) {
  const fs::path d = tempDir("transfer-tracker-mismatch");
  const nlohmann::json methods = {simMethod("conf", .7, .9), simMethod("conf-pred", .6, .8),
                                  simMethod("fg3dmot", .65, .7), simMethod("ab3dmot", .5, .6)};
  writeResults(d / "defaults" / "results.json", methods);
  std::ofstream(d / "defaults" / "run_config.json") << R"({"tracker_yaml": ""})";
  writeResults(d / "tuned" / "results.json", methods);
  std::ofstream(d / "tuned" / "run_config.json")
      << R"({"tracker_yaml": "{report_min_mean_confidence: 0.7}\n"})";
  writeKittiReplay(d / "k");
  const auto [doc, text] = runTransfer({d / "defaults", d / "tuned"}, d / "k", d / "out");
  ASSERT_EQ(doc["tracker_mismatch"].size(), 1u) << doc["tracker_mismatch"].dump();
  EXPECT_NE(doc["tracker_mismatch"][0]["run"].get<std::string>().find("tuned"), std::string::npos);
  EXPECT_EQ(doc["tracker_mismatch"][0]["tracker_yaml"], "{report_min_mean_confidence: 0.7}");
  EXPECT_NE(text.find("warning: 1 of 2 suite runs ran with tracker settings"), std::string::npos)
      << text;
  // every run as the replay: no warning
  const std::string same = runTransfer({d / "defaults"}, d / "k", d / "out-same").second;
  EXPECT_EQ(same.find("warning"), std::string::npos) << same;
}

/// A run's method entry with the CLEAR MOT counts behind its MOTA (fn + fp = errors).
nlohmann::json countedMethod(const std::string& name, long num_gt, long errors) {
  nlohmann::json m =
      simMethod(name, 0.9 - 0.001 * errors, 1.0 - static_cast<double>(errors) / num_gt);
  m["idsw"] = 0;
  m["clear_counts"] = {{"num_gt", num_gt}, {"tp", num_gt - errors}, {"fp", 0}, {"fn", errors}};
  return m;
}

// The devkit pools its sequences; with the runs' counts the suite is also pooled that way (a
// 10-box scenario does not weigh as much as a 1000-box one), its tau reported beside the mean's.
TEST(FidelityTransfer, RunsWithCountsAreAlsoPooledAsTheDevkitPoolsSequences) {
  const fs::path d = tempDir("transfer-pooled");
  // Small run: fg3dmot ahead (MOTA .5 vs 0); large run: conf ahead (.9 vs .8). Mean: fg3dmot
  // .65 > conf .45; pooled: conf .891 > fg3dmot .797.
  writeResults(d / "small" / "results.json",
               {countedMethod("conf", 10, 10), countedMethod("conf-pred", 10, 9),
                countedMethod("fg3dmot", 10, 5), countedMethod("ab3dmot", 10, 8)});
  writeResults(d / "large" / "results.json",
               {countedMethod("conf", 1000, 100), countedMethod("conf-pred", 1000, 400),
                countedMethod("fg3dmot", 1000, 200), countedMethod("ab3dmot", 1000, 300)});
  writeKittiReplay(d / "k");
  const nlohmann::json doc = runTransfer({d / "small", d / "large"}, d / "k", d / "out").first;
  bool seen = false;
  for (const auto& e : doc["entries"]) {
    if (e["class"] != "car" || e["metric"] != "mota") continue;
    seen = true;
    EXPECT_NEAR(e["suite_pooled"]["conf"].get<double>(), 1.0 - 110.0 / 1010.0, 1e-12);
    EXPECT_NEAR(e["suite_pooled"]["fg3dmot"].get<double>(), 1.0 - 205.0 / 1010.0, 1e-12);
    EXPECT_NEAR(e["tau_pooled"].get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(e["suite_mean"]["conf"].get<double>(), 0.45, 1e-12);  // the verdict's basis
    EXPECT_LT(e["tau"].get<double>(), 1.0);
  }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace slammot::driver
