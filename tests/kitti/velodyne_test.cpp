#include "eval/kitti/velodyne.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "eval/kitti/point_times.hpp"
#include "kitti_test_util.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using slammot::test::expectParseError;

TEST(KittiVelodyne, ReadsTheTrackingScan) {
  SLAMMOT_REQUIRE_KITTI();
  const PointCloud cloud = readVelodyneBin(test::kittiDir() / "velodyne/0000/000000.bin");
  ASSERT_EQ(cloud.size(), 123397u);  // PROVENANCE.md
  ASSERT_TRUE(cloud.consistent());
  ASSERT_EQ(cloud.intensity.size(), cloud.size());
  double max_range = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    max_range = std::max(max_range, static_cast<double>(cloud.xyz_m[i].norm()));
    EXPECT_GE(cloud.intensity[i], 0.0f);
    EXPECT_LE(cloud.intensity[i], 1.0f);
  }
  EXPECT_GT(max_range, 50.0);  // HDL-64E reaches ~120 m
  EXPECT_LT(max_range, 130.0);
}

TEST(KittiVelodyne, ReadsOdometryAndObjectScans) {
  SLAMMOT_REQUIRE_KITTI();
  for (int f = 0; f <= 5; ++f) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.bin", f);
    const auto path = test::kittiDir() / "odometry/sequences/00/velodyne" / name;
    EXPECT_EQ(readVelodyneBin(path).size() * 16, std::filesystem::file_size(path));
  }
  for (const char* name : {"000000.bin", "000001.bin", "000002.bin"})
    EXPECT_GT(readVelodyneBin(test::kittiDir() / "object/training/velodyne" / name).size(),
              100000u);
}

TEST(KittiVelodyne, RoundTripIsBitExact) {
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) {
    cloud.xyz_m.emplace_back(0.25f * i, -1.5f + i, 1e-3f * i * i);
    cloud.intensity.push_back(static_cast<float>(i) / 100.0f);
  }
  test::TempDir dir("velo_rt");
  writeVelodyneBin(dir.path() / "a.bin", cloud);
  const PointCloud back = readVelodyneBin(dir.path() / "a.bin");
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(back.xyz_m[i], cloud.xyz_m[i]);
    EXPECT_EQ(back.intensity[i], cloud.intensity[i]);
  }
  EXPECT_EQ(std::filesystem::file_size(dir.path() / "a.bin"), 1600u);
}

TEST(KittiVelodyne, CorruptScansAreNamedErrors) {
  PointCloud cloud;
  cloud.xyz_m = {{1, 2, 3}, {4, 5, 6}};
  const std::string bytes = formatVelodyneBin(cloud);
  expectParseError([&] { parseVelodyneBin(bytes.substr(0, 31), "cut.bin"); }, "cut.bin", 0, 0,
                   "not a multiple of 16");
  expectParseError([&] { parseVelodyneBin("", "empty.bin"); }, "empty.bin", 0, 0, "empty scan");
  std::string nan_bytes = bytes;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan_bytes.data() + 20, &nan, 4);
  expectParseError([&] { parseVelodyneBin(nan_bytes, "nan.bin"); }, "nan.bin", 0, 0,
                   "point 1 (byte 20)");
  EXPECT_THROW(readVelodyneBin("/nonexistent/x.bin"), std::runtime_error);
}

TEST(KittiPointTimes, RoundTripAndNamedErrors) {
  const std::vector<float> times = {0.0f, 0.025f, 0.05f, 0.0999f};
  test::TempDir dir("point_times");
  const auto file = pointTimesDir(dir.path(), "0003") / "000007.bin";
  EXPECT_EQ(file, dir.path() / "velodyne_point_times" / "0003" / "000007.bin");
  writePointTimes(file, times);
  EXPECT_EQ(readPointTimes(file, 4), times);
  // A time file that belongs to another scan (other point count) or holds garbage is refused.
  expectParseError([&] { readPointTimes(file, 5); }, file.string(), 0, 0,
                   "size 16 bytes, expected 20 (one float32 for each of the 5 points");
  std::string bytes(8, '\0');
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 4, &nan, 4);
  expectParseError([&] { parsePointTimes(bytes, 2, "t.bin"); }, "t.bin", 0, 0, "time of point 1");
}

}  // namespace
}  // namespace slammot::eval
