#include <gtest/gtest.h>

#include <set>

#include "driver/run/results_json.hpp"
#include "driver/run/results_table.hpp"
#include "driver/version.hpp"

namespace slammot::driver {
namespace {

std::set<std::string> keysOf(const nlohmann::json& j) {
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  return keys;
}

MethodScores sampleScores() {
  MethodScores s;
  s.method = "conf";
  s.mota = 0.81;
  s.motp = 0.7;
  s.hota = 0.66;
  s.deta = 0.6;
  s.assa = 0.72;
  s.idsw = 3;
  s.frag = 5;
  s.num_gt = 100;
  s.tp = 90;
  s.fp = 6;
  s.fn = 10;
  s.recall = 0.9;
  s.precision = 0.95;
  s.id_recovery = {{1, 1.0}, {4, 0.5}};
  s.id_recovery_gaps = {{1, 10}, {4, 2}};
  s.ate_rmse = 0.21;
  s.ate_mean = 0.18;
  s.timing = {3.5, 1.25, 2.0, 7.0, 9.5};
  return s;
}

TEST(ResultsJson, KeysAreExactlyThoseOfResultsJsonDoc) {
  const RunResults r{"intersection-occlusion", 42, {sampleScores()}};
  const nlohmann::json j = toJson(r);
  // docs/results-json.md and schema_version (docs/schemas/run-results.schema.json).
  EXPECT_EQ(keysOf(j), (std::set<std::string>{"schema_version", "scenario", "seed", "methods"}));
  EXPECT_EQ(j.at("schema_version").get<int>(), kJsonSchemaVersion);
  ASSERT_EQ(j.at("methods").size(), 1u);
  const auto& m = j.at("methods")[0];
  EXPECT_EQ(keysOf(m),
            (std::set<std::string>{"method", "mota", "motp", "hota", "deta", "assa", "idsw", "frag",
                                   "recall", "precision", "id_recovery", "ate_rmse", "ate_mean",
                                   "ego_nees_mean", "ego_nees_samples", "ego_nees_band_low",
                                   "ego_nees_band_high", "timing_ms", "clear_counts"}));
  EXPECT_EQ(keysOf(m.at("clear_counts")), (std::set<std::string>{"num_gt", "tp", "fp", "fn"}));
  EXPECT_EQ(keysOf(m.at("timing_ms")), (std::set<std::string>{"odometry_ms", "association_ms",
                                                              "solve_ms", "core_ms", "sim_ms"}));
  EXPECT_EQ(keysOf(m.at("id_recovery")), (std::set<std::string>{"1", "4"}));
  EXPECT_EQ(m.at("idsw").get<int>(), 3);
  EXPECT_DOUBLE_EQ(m.at("id_recovery").at("4").get<double>(), 0.5);
  EXPECT_EQ(j.at("seed").get<int>(), 42);
}

TEST(ResultsJson, RoundTripsAndWritesNaNAsNull) {
  MethodScores s = sampleScores();
  s.hota = MethodScores::kNaN;
  const nlohmann::json j = toJson(RunResults{"smoke", 1, {s}});
  EXPECT_TRUE(j.at("methods")[0].at("hota").is_null());
  const RunResults back = runResultsFromJson(nlohmann::json::parse(j.dump()), "mem");
  ASSERT_EQ(back.methods.size(), 1u);
  EXPECT_TRUE(std::isnan(back.methods[0].hota));
  EXPECT_DOUBLE_EQ(back.methods[0].mota, 0.81);
  EXPECT_EQ(back.methods[0].frag, 5);
  EXPECT_EQ(back.methods[0].num_gt, 100);
  EXPECT_EQ(back.methods[0].fp, 6);
  EXPECT_EQ(back.methods[0].fn, 10);
  EXPECT_DOUBLE_EQ(back.methods[0].timing.sim_ms, 9.5);
  EXPECT_EQ(back.methods[0].id_recovery.at(4), 0.5);
  EXPECT_TRUE(std::isnan(back.methods[0].ego_nees_mean));  // no covariances: null, 0 samples
  EXPECT_EQ(back.methods[0].ego_nees_samples, 0);
}

TEST(ResultsJson, EgoNeesRoundTripsAndOlderFilesWithoutItStillRead) {
  MethodScores s = sampleScores();
  s.ego_nees_mean = 6.5;
  s.ego_nees_samples = 12;
  s.ego_nees_band_low = 4.1;
  s.ego_nees_band_high = 8.3;
  nlohmann::json j = toJson(RunResults{"smoke", 1, {s}});
  const RunResults back = runResultsFromJson(nlohmann::json::parse(j.dump()), "mem");
  EXPECT_DOUBLE_EQ(back.methods[0].ego_nees_mean, 6.5);
  EXPECT_EQ(back.methods[0].ego_nees_samples, 12);
  EXPECT_DOUBLE_EQ(back.methods[0].ego_nees_band_high, 8.3);
  for (const char* k :
       {"ego_nees_mean", "ego_nees_samples", "ego_nees_band_low", "ego_nees_band_high"}) {
    j["methods"][0].erase(k);
  }
  const RunResults old = runResultsFromJson(j, "old/results.json");
  EXPECT_TRUE(std::isnan(old.methods[0].ego_nees_mean));
}

TEST(ResultsJson, MissingKeyIsNamed) {
  nlohmann::json j = toJson(RunResults{"smoke", 1, {sampleScores()}});
  j["methods"][0].erase("assa");
  try {
    runResultsFromJson(j, "x/results.json");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x/results.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'assa'"), std::string::npos);
  }
}

TEST(ResultsJson, PooledRecoveryWeightsByGapCount) {
  const MethodScores s = sampleScores();
  EXPECT_DOUBLE_EQ(s.pooledIdRecovery(), (10 * 1.0 + 2 * 0.5) / 12.0);
  MethodScores none;
  EXPECT_TRUE(std::isnan(none.pooledIdRecovery()));
}

TEST(ResultsTable, OneRowPerMethodWithTheFigures) {
  MethodScores a = sampleScores(), b = sampleScores();
  b.method = "ab3dmot";
  b.idsw = 17;
  const std::string table = formatResultsTable("smoke", 100, {a, b});
  EXPECT_NE(table.find("MOTA"), std::string::npos);
  EXPECT_NE(table.find("IDSW"), std::string::npos);
  EXPECT_NE(table.find("0.8100"), std::string::npos);
  EXPECT_NE(table.find("ab3dmot"), std::string::npos);
  EXPECT_NE(table.find(" 17 "), std::string::npos);
}

}  // namespace
}  // namespace slammot::driver
