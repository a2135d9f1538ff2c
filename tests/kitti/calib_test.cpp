#include "eval/kitti/calib.hpp"

#include <gtest/gtest.h>

#include "kitti_test_util.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using slammot::test::expectParseError;

bool sameCalib(const KittiCalib& a, const KittiCalib& b) {
  return a.P2 == b.P2 && a.R_rect == b.R_rect && a.Tr_velo_cam == b.Tr_velo_cam &&
         a.Tr_imu_velo == b.Tr_imu_velo;
}

TEST(KittiCalib, BothSpellingsGiveIdenticalMatrices) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib colon = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  const KittiCalib original = readKittiCalib(test::kittiDir() / "calib_original_format/0000.txt");
  EXPECT_TRUE(sameCalib(colon, original));
  EXPECT_DOUBLE_EQ(colon.P2(0, 0), 721.5377);
  EXPECT_DOUBLE_EQ(colon.R_rect(0, 1), 9.837760e-03);
  EXPECT_DOUBLE_EQ(colon.Tr_velo_cam(2, 3), -2.717806e-01);
  EXPECT_DOUBLE_EQ(colon.Tr_imu_velo(0, 3), -8.086759e-01);
  // LiDAR x (forward) is camera z; the LiDAR sits 0.27 m behind camera 0.
  const Eigen::Vector3d ahead = rectFromVelo(colon) * Eigen::Vector3d(10, 0, 0);
  EXPECT_NEAR(ahead.z(), 10.0 - 0.27, 0.01);
  EXPECT_NEAR(ahead.x(), 0.0, 0.1);
  EXPECT_NEAR(ahead.y(), 0.0, 0.1);
}

TEST(KittiCalib, ParsesEverySequenceAndTheObjectCalib) {
  SLAMMOT_REQUIRE_KITTI();
  for (int seq = 0; seq <= 20; ++seq) {
    char name[16];
    std::snprintf(name, sizeof(name), "%04d.txt", seq);
    const KittiCalib c = readKittiCalib(test::kittiDir() / "calib" / name);
    EXPECT_GT(c.P2(0, 0), 700.0) << name;
    EXPECT_TRUE(hasImuToVelo(c)) << name;
    EXPECT_NEAR(c.R_rect.determinant(), 1.0, 1e-5) << name;
  }
  const KittiCalib obj = readKittiCalib(test::kittiDir() / "object/training/calib/000000.txt");
  EXPECT_DOUBLE_EQ(obj.P2(0, 0), 707.0493);
}

TEST(KittiCalib, WriterUsesTheOriginalSpellingAndRoundTrips) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib c = readKittiCalib(test::kittiDir() / "calib/0005.txt");
  const std::string text = formatKittiCalib(c);
  EXPECT_NE(text.find("R_rect "), std::string::npos);
  EXPECT_NE(text.find("Tr_velo_cam "), std::string::npos);
  EXPECT_NE(text.find("Tr_imu_velo "), std::string::npos);
  EXPECT_EQ(text.find("R0_rect"), std::string::npos);
  test::TempDir dir("calib_rt");
  writeKittiCalib(dir.path() / "c.txt", c);
  EXPECT_TRUE(sameCalib(readKittiCalib(dir.path() / "c.txt"), c));
}

TEST(KittiCalib, TrImuVeloIsOptional) {
  const std::string text =
      "P2: 700 0 600 45 0 700 170 0.2 0 0 1 0.003\n"
      "R_rect 1 0 0 0 1 0 0 0 1\n"
      "Tr_velo_cam 0 -1 0 0 0 0 -1 0 1 0 0 0\n";
  const KittiCalib c = parseKittiCalib(text, "mem");
  EXPECT_FALSE(hasImuToVelo(c));
  EXPECT_DOUBLE_EQ(c.P2(1, 3), 0.2);
}

TEST(KittiCalib, CorruptFilesAreNamedErrors) {
  const std::string p2 = "P2: 700 0 600 45 0 700 170 0.2 0 0 1 0.003\n";
  const std::string rr = "R0_rect: 1 0 0 0 1 0 0 0 1\n";
  const std::string tr = "Tr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0 0 0\n";
  // Cut line: the last matrix lost its last two numbers.
  expectParseError([&] { parseKittiCalib(p2 + rr + "Tr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0", "c"); },
                   "c", 3, 1, "expected 13 columns, found 11");
  // Text in a number: column of the bad token.
  expectParseError([&] { parseKittiCalib(p2 + "R0_rect: 1 0 x1 0 1 0 0 0 1\n" + tr, "c"); }, "c", 2,
                   14, "'x1'");
  // Too many columns: column of the first surplus token.
  expectParseError([&] { parseKittiCalib(p2 + "R0_rect: 1 0 0 0 1 0 0 0 1 7\n" + tr, "c"); }, "c",
                   2, 28, "expected 10 columns");
  expectParseError([&] { parseKittiCalib("", "empty"); }, "empty", 1, 1, "empty calibration");
  expectParseError([&] { parseKittiCalib(" \n\n", "blank"); }, "blank", 1, 1, "empty calibration");
  expectParseError([&] { parseKittiCalib(p2 + tr, "c"); }, "c", 0, 0,
                   "missing calibration key R_rect");
  expectParseError([&] { parseKittiCalib(p2 + rr + tr + "Q9: 1\n", "c"); }, "c", 4, 1,
                   "unknown calibration key 'Q9:'");
  expectParseError([&] { parseKittiCalib(p2 + rr + tr + "R_rect 1 0 0 0 1 0 0 0 1\n", "c"); }, "c",
                   4, 1, "repeated (first on line 2)");
  expectParseError([&] { parseKittiCalib(p2 + "R0_rect: 1 0 nan 0 1 0 0 0 1\n" + tr, "c"); }, "c",
                   2, 14, "finite number");
  EXPECT_THROW(readKittiCalib("/nonexistent/calib.txt"), std::runtime_error);
}

}  // namespace
}  // namespace slammot::eval
