// A frame over TrackerConfig::flood_warning_detections is named once per stream, and a stream
// below it says nothing.

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/run/flood_watch.hpp"
#include "eval/kitti/input_warnings.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot::driver {
namespace {

struct Warnings {
  std::vector<std::string> seen;
  Warnings() {
    eval::setInputWarningSink([this](const std::string& m) { seen.push_back(m); });
  }
  ~Warnings() { eval::setInputWarningSink({}); }
};

TEST(FloodWatch, NamesTheStreamFrameAndCountOnce) {
  Warnings w;
  FloodWatch watch("sequence 0003", 500);
  watch.observe(0, 499);
  watch.observe(1, 500);
  EXPECT_TRUE(w.seen.empty()) << "at the limit is not a flood";
  watch.observe(2, 1043);
  watch.observe(3, 2000);
  ASSERT_EQ(w.seen.size(), 1u);
  EXPECT_NE(w.seen[0].find("sequence 0003: frame 2 brings 1043 detections"), std::string::npos)
      << w.seen[0];
  EXPECT_NE(w.seen[0].find("tracker.flood_warning_detections = 500"), std::string::npos);
}

TEST(FloodWatch, DefaultLimitIsValidAndInvalidLimitsAreRejected) {
  TrackerConfig c;
  EXPECT_GE(c.window.flood_warning_detections, 1);
  EXPECT_NO_THROW(validateTrackerConfig(c));
  c.window.flood_warning_detections = 0;
  EXPECT_THROW(validateTrackerConfig(c), std::invalid_argument);
}

}  // namespace
}  // namespace slammot::driver
