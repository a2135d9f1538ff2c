#include "eval/kitti/score_calibration.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace slammot::eval {
namespace {

TEST(ScoreCalibration, IdentityRejectsScoresOutsideTheUnitInterval) {
  const ScoreCalibration id = parseScoreCalibration("identity");
  EXPECT_EQ(id.kind, ScoreCalibration::kIdentity);
  EXPECT_DOUBLE_EQ(*id.apply(0.7), 0.7);
  EXPECT_FALSE(id.apply(8.3).has_value());  // a PointRCNN logit
  EXPECT_FALSE(id.apply(-0.1).has_value());
  EXPECT_FALSE(id.apply(std::numeric_limits<double>::quiet_NaN()).has_value());
}

TEST(ScoreCalibration, SigmoidMapsLogits) {
  const ScoreCalibration s = parseScoreCalibration("sigmoid");
  EXPECT_DOUBLE_EQ(*s.apply(0.0), 0.5);
  EXPECT_NEAR(*s.apply(8.2981), 1.0 / (1.0 + std::exp(-8.2981)), 1e-15);
  const ScoreCalibration shifted = parseScoreCalibration("sigmoid:0.5:-1");
  EXPECT_DOUBLE_EQ(*shifted.apply(2.0), 0.5);
  EXPECT_LT(*shifted.apply(-1e6), 1e-12);
  EXPECT_EQ(toString(shifted), "sigmoid:0.5:-1");
}

TEST(ScoreCalibration, LinearClampsToTheStatedRange) {
  const ScoreCalibration l = parseScoreCalibration("linear:0.0625:0");
  EXPECT_DOUBLE_EQ(*l.apply(8.0), 0.5);
  EXPECT_DOUBLE_EQ(*l.apply(20.0), 1.0);
  EXPECT_DOUBLE_EQ(*l.apply(-1.0), 0.0);
  EXPECT_EQ(parseScoreCalibration(toString(l)).scale, 0.0625);
}

TEST(ScoreCalibration, BadSpecsAreErrors) {
  for (const char* spec : {"", "sigmod", "linear", "linear:1", "sigmoid:a:0", "linear:0:1",
                           "identity:1:0", "sigmoid:1:0:3"}) {
    EXPECT_THROW(parseScoreCalibration(spec), std::invalid_argument) << spec;
  }
}

}  // namespace
}  // namespace slammot::eval
