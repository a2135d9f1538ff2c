// The `expected:` block parser and the figure check (fast; no simulation).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "expected_figures.hpp"

namespace slammot::test {
namespace {

TEST(ExpectedFigures, ParsesFramesAndBounds) {
  const ExpectedFigures f = parseExpectedFigures(
      "frames: 150\n"
      "conf: {mota_min: 0.8, hota_min: 0.55, idsw_max: 12, ate_rmse_max_m: 0.5}\n"
      "ab3dmot: {idsw_max: 3}\n",
      "s.yaml");
  EXPECT_EQ(f.frames, 150);
  ASSERT_EQ(f.methods.size(), 2u);
  const MethodBounds& c = f.methods.at("conf");
  EXPECT_DOUBLE_EQ(*c.mota_min, 0.8);
  EXPECT_DOUBLE_EQ(*c.hota_min, 0.55);
  EXPECT_EQ(*c.idsw_max, 12);
  EXPECT_DOUBLE_EQ(*c.ate_rmse_max_m, 0.5);
  const MethodBounds& a = f.methods.at("ab3dmot");
  EXPECT_FALSE(a.mota_min.has_value());
  EXPECT_EQ(*a.idsw_max, 3);
}

void expectError(const std::string& yaml, const std::string& fragment) {
  try {
    parseExpectedFigures(yaml, "scenarios/x/scenario.yaml");
    ADD_FAILURE() << "no error for: " << yaml;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("scenarios/x/scenario.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

TEST(ExpectedFigures, RejectsBadBlocks) {
  expectError("", "missing");
  expectError("conf: {mota_min: 0.5}", "expected.frames");
  expectError("frames: 0\nconf: {mota_min: 0.5}", "expected.frames");
  expectError("frames: 100", "no method figures");
  expectError("frames: 100\nconfx: {mota_min: 0.5}", "expected.confx: unknown key");
  expectError("frames: 100\nconf: {mota_mn: 0.5}", "expected.conf.mota_mn: unknown key");
  expectError("frames: 100\nconf: {idsw_max: 2.5}", "expected.conf.idsw_max");
  expectError("frames: 100\nconf: {idsw_max: -1}", "expected.conf.idsw_max");
  expectError("frames: 100\nconf: {mota_min: high}", "expected.conf.mota_min");
  expectError("frames: 100\nconf: {ate_rmse_max_m: .nan}", "expected.conf.ate_rmse_max_m");
  expectError("frames: 100\nconf: 0.5", "expected.conf");
  expectError("frames: [100", "does not parse");
}

driver::MethodScores scores(double mota, double hota, int idsw, double ate) {
  driver::MethodScores s;
  s.method = "conf";
  s.mota = mota;
  s.hota = hota;
  s.idsw = idsw;
  s.ate_rmse = ate;
  return s;
}

TEST(ExpectedFigures, CheckPassesWithinBounds) {
  MethodBounds b{0.8, 0.5, 10, 0.5};
  EXPECT_TRUE(checkFigures("smoke", scores(0.8, 0.6, 10, 0.5), b).empty());
  EXPECT_TRUE(checkFigures("smoke", scores(0.1, 0.0, 99, 9.0), MethodBounds{}).empty());
}

TEST(ExpectedFigures, CheckNamesEveryBrokenBound) {
  const MethodBounds b{0.8, 0.5, 10, 0.5};
  const auto broken = checkFigures("roundabout", scores(0.7123, 0.4, 11, 0.75), b);
  ASSERT_EQ(broken.size(), 4u);
  EXPECT_EQ(broken[0], "roundabout / conf: MOTA 0.7123 < mota_min 0.8000");
  EXPECT_EQ(broken[1], "roundabout / conf: HOTA 0.4000 < hota_min 0.5000");
  EXPECT_EQ(broken[2], "roundabout / conf: IDSW 11 > idsw_max 10");
  EXPECT_EQ(broken[3], "roundabout / conf: ATE RMSE 0.750 m > ate_rmse_max_m 0.500 m");
}

TEST(ExpectedFigures, CheckBoundsGivesEveryVerdictWithMeasuredAndThreshold) {
  const auto checks =
      checkBounds("smoke", scores(0.9, 0.4, 3, 0.2), MethodBounds{0.8, 0.5, {}, 0.5});
  ASSERT_EQ(checks.size(), 3u) << "idsw_max is not set, so not checked";
  EXPECT_EQ(checks[0].bound, "mota_min");
  EXPECT_TRUE(checks[0].passed);
  EXPECT_DOUBLE_EQ(checks[0].measured, 0.9);
  EXPECT_DOUBLE_EQ(checks[0].threshold, 0.8);
  EXPECT_EQ(checks[0].message, "smoke / conf: MOTA 0.9000 >= mota_min 0.8000");
  EXPECT_FALSE(checks[1].passed);
  EXPECT_EQ(checks[1].message, "smoke / conf: HOTA 0.4000 < hota_min 0.5000");
  EXPECT_EQ(checks[2].bound, "ate_rmse_max_m");
  EXPECT_TRUE(checks[2].passed);
  EXPECT_EQ(checks[2].message, "smoke / conf: ATE RMSE 0.200 m <= ate_rmse_max_m 0.500 m");
}

TEST(ExpectedFigures, NaNFigureBreaksItsBound) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto broken =
      checkFigures("smoke", scores(nan, 0.9, 0, nan), MethodBounds{0.5, {}, {}, 1.0});
  EXPECT_EQ(broken.size(), 2u);
}

// Per-class bounds (issue 20): `classes.<class>.<method>`, checked against the method's class
// entries; a class the run did not score fails.
TEST(ExpectedFigures, ParsesAndChecksClassBounds) {
  const ExpectedFigures f = parseExpectedFigures(
      "frames: 100\n"
      "conf: {mota_min: 0.5}\n"
      "classes:\n"
      "  pedestrian:\n"
      "    conf: {mota_min: 0.6, idsw_max: 4}\n"
      "  cyclist:\n"
      "    conf: {hota_min: 0.3}\n",
      "s.yaml");
  ASSERT_EQ(f.classes.size(), 2u);
  EXPECT_DOUBLE_EQ(*f.classes.at("pedestrian").at("conf").mota_min, 0.6);
  driver::MethodScores s = scores(0.9, 0.8, 1, 0.1);
  s.classes.push_back({"pedestrian", scores(0.55, 0.5, 2, 0.1)});
  const auto checks = checkClassBounds("school", s, f);
  ASSERT_EQ(checks.size(), 3u);    // two pedestrian bounds, one cyclist bound (class missing)
  EXPECT_FALSE(checks[0].passed);  // cyclist first (map order): not scored
  EXPECT_NE(checks[0].message.find("school / conf / cyclist: HOTA"), std::string::npos)
      << checks[0].message;
  EXPECT_FALSE(checks[1].passed);
  EXPECT_NE(checks[1].message.find("conf / pedestrian: MOTA 0.5500 < mota_min 0.6000"),
            std::string::npos)
      << checks[1].message;
  EXPECT_TRUE(checks[2].passed);
  s.method = "ab3dmot";  // no class bounds for this method
  EXPECT_TRUE(checkClassBounds("school", s, f).empty());
}

TEST(ExpectedFigures, RejectsBadClassBlocks) {
  expectError("frames: 10\nconf: {}\nclasses: {truck: {conf: {mota_min: 1}}}\n", "classes.truck");
  expectError("frames: 10\nconf: {}\nclasses: {car: {confx: {mota_min: 1}}}\n",
              "classes.car.confx");
  expectError("frames: 10\nconf: {}\nclasses: {car: {conf: {motamin: 1}}}\n",
              "classes.car.conf.motamin");
  expectError("frames: 10\nconf: {}\nclasses: [car]\n", "classes");
}

}  // namespace
}  // namespace slammot::test
