// The shared plausibility table: every KITTI reader rejects finite but absurd values with a
// file:line:col error naming the field and the rule, and the real data still reads.

#include "eval/kitti/plausibility.hpp"

#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/detections_file.hpp"
#include "eval/kitti/oxts.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "kitti_test_util.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using plausibility::Quantity;
using slammot::test::expectParseError;

TEST(Plausibility, TableBoundsAndMessages) {
  EXPECT_FALSE(plausibility::violation(Quantity::kBoxSize, 35.2));  // the KITTI tram
  EXPECT_TRUE(plausibility::violation(Quantity::kBoxSize, 0.0));
  EXPECT_TRUE(plausibility::violation(Quantity::kBoxSize, 50.01));
  EXPECT_TRUE(plausibility::violation(Quantity::kPosition, 1e300));
  EXPECT_TRUE(plausibility::violation(Quantity::kTrackId, -2));
  EXPECT_FALSE(plausibility::violation(Quantity::kTrackId, -1));
  EXPECT_TRUE(plausibility::violation(Quantity::kFrame, 1e6));
  EXPECT_TRUE(plausibility::violation(Quantity::kScore, std::nan("")));
  EXPECT_EQ(*plausibility::violation(Quantity::kBoxSize, 1e300),
            "1e+300 is not in (0, 50] m (the longest KITTI label, a tram, is 35.2 m)");
  EXPECT_FALSE(plausibility::rotationViolation(Eigen::Matrix3d::Identity()));
  EXPECT_TRUE(plausibility::rotationViolation(Eigen::Matrix3d::Zero()));
  EXPECT_TRUE(plausibility::rotationViolation(-Eigen::Matrix3d::Identity()));  // det -1
}

// One Car line of the AB3DMOT layout with field `col` (0-based) replaced by `value`.
std::string detLine(std::size_t col, const std::string& value) {
  std::vector<std::string> f = {"0",    "2",    "298.3", "165.1", "458.2", "293.4", "8.29", "1.96",
                                "1.81", "4.75", "-4.57", "1.84",  "13.53", "-2.11", "-1.78"};
  f[col] = value;
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
  return out + "\n";
}

int columnOf(const std::string& line, std::size_t col) {
  std::size_t pos = 0;
  for (std::size_t i = 0; i < col; ++i) pos = line.find(',', pos) + 1;
  return static_cast<int>(pos) + 1;
}

TEST(Plausibility, DetectionReaderNamesFieldAndRule) {
  DetectionReadOptions o;
  o.score_calibration = parseScoreCalibration("sigmoid");
  const struct {
    std::size_t col;
    const char* value;
    const char* fragment;
  } cases[] = {
      {9, "1e300", "box size l: 1e+300 is not in (0, 50] m"},
      {7, "-1.5", "box size h: -1.5 is not in (0, 50]"},
      {10, "1e300", "x: 1e+300 is not in [-1000, 1000] m (within 1 km of the sensor)"},
      {13, "1e300", "rotation_y: 1e+300 is not in"},
      {6, "1e300", "score: 1e+300 is not in"},
      {2, "1e300", "bbox_left: 1e+300 is not in"},
      {0, "2000000", "frame: 2e+06 is not in [0, 1e+06)"},
  };
  for (const auto& c : cases) {
    const std::string line = detLine(c.col, c.value);
    DetectionsPerFrame out;
    expectParseError(
        [&] {
          parseAb3dmotDetections(line, "d.txt", ObjectClass::kCar, Eigen::Affine3d::Identity(), o,
                                 out);
        },
        "d.txt", 1, columnOf(line, c.col), c.fragment);
  }
}

std::string trackLine(int col, const std::string& value, const std::string& type = "Car") {
  std::vector<std::string> f = {"0",     "1",     type,    "0",     "0",     "-1.79",
                                "296.7", "161.8", "455.2", "292.4", "2.00",  "1.82",
                                "4.43",  "-4.55", "1.86",  "13.41", "-2.12", "0.93"};
  f[static_cast<std::size_t>(col)] = value;
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i) out += (i ? " " : "") + f[i];
  return out + "\n";
}

KittiTrackingSequence parseResults(const std::string& text, int num_frames = 0) {
  std::istringstream in(text);
  return parseKittiTracking(in, "r.txt", KittiTrackingKind::kResults, num_frames);
}

TEST(Plausibility, ResultReaderRejectsWhatTheDetectionReaderRejects) {
  EXPECT_EQ(parseResults(trackLine(0, "0")).size(), 1u);
  expectParseError([] { parseResults(trackLine(12, "-4.43")); }, "r.txt", 1, 0,
                   "field 13 (length): -4.43 is not in (0, 50] m");
  expectParseError([] { parseResults(trackLine(1, "-3")); }, "r.txt", 1, 0,
                   "field 2 (track_id): -3 is not in [-1, 1e+08]");
  expectParseError([] { parseResults(trackLine(0, "100000"), 447); }, "r.txt", 1, 1,
                   "frame 100000 beyond the sequence's 447 frames");
  expectParseError([] { parseResults(trackLine(0, "5000000")); }, "r.txt", 1, 1,
                   "field 1 (frame): 5e+06 is not in");
  expectParseError([] { parseResults(trackLine(13, "1e300")); }, "r.txt", 1, 0,
                   "field 14 (x): 1e+300 is not in [-1000, 1000] m");
  expectParseError([] { parseResults(trackLine(17, "1e300")); }, "r.txt", 1, 0, "field 18 (score)");
  // DontCare keeps its 3D sentinels (-1 sizes, -1000 m), as in every KITTI label file.
  std::istringstream dc(
      "0 -1 DontCare -1 -1 -10 219.3 188.5 245.5 218.6 -1 -1 -1 -1000 -1000 -1000 -10\n");
  EXPECT_EQ(parseKittiTracking(dc, "l.txt", KittiTrackingKind::kLabels).size(), 1u);
}

const char* kCalib =
    "P2: 721.5377 0 609.5593 44.85728 0 721.5377 172.854 0.2163791 0 0 1 0.002745884\n"
    "R0_rect: 0.9999128 0.01009263 -0.008511932 -0.01012729 0.9999406 -0.004037671 "
    "0.008470675 0.004123522 0.9999556\n";
const char* kTrGood =
    "Tr_velo_to_cam: 0.007533745 -0.9999714 -0.000616602 -0.004069766 0.01480249 0.0007280733 "
    "-0.9998902 -0.07631618 0.9998621 0.007523790 0.01480755 -0.2717806\n";

TEST(Plausibility, CalibrationMustBeRigid) {
  EXPECT_NO_THROW(parseKittiCalib(std::string(kCalib) + kTrGood, "c.txt"));
  expectParseError(
      [] {
        parseKittiCalib(std::string(kCalib) + "Tr_velo_to_cam: 0 0 0 0 0 0 0 0 0 0 0 0\n", "c.txt");
      },
      "c.txt", 3, 17, "Tr_velo_cam: rotation is not orthonormal");
  expectParseError(
      [] {
        parseKittiCalib(std::string(kTrGood) +
                            "P2: 0 0 609 44 0 721 172 0.2 0 0 1 0\nR_rect 1 0 0 0 1 0 0 0 1\n",
                        "c.txt");
      },
      "c.txt", 2, 5, "P2 fx: 0 is not in (0, 100000] px");
  expectParseError(
      [] {
        parseKittiCalib(std::string(kTrGood) +
                            "P2: 700 0 609 44 0 721 172 0.2 0 0 1 0\nR_rect 2 0 0 0 1 0 0 0 1\n",
                        "c.txt");
      },
      "c.txt", 3, 8, "R_rect: rotation is not orthonormal");
  expectParseError(
      [] {
        parseKittiCalib(std::string(kCalib) + "Tr_velo_cam 1 0 0 1e300 0 1 0 0 0 0 1 0\n", "c.txt");
      },
      "c.txt", 3, 0, "Tr_velo_cam translation: 1e+300 is not in [-10, 10] m");
}

TEST(Plausibility, PosesAndOxtsAreBounded) {
  const std::string I = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  expectParseError([&] { parseKittiPoses(I + "1 0 0 1e300 0 1 0 0 0 0 1 0\n", "p"); }, "p", 2, 7,
                   "translation x: 1e+300 is not in [-100000, 100000] m");
  expectParseError([&] { parseKittiPoses(I + "1 0 0 900 0 1 0 0 0 0 1 0\n", "p"); }, "p", 2, 7,
                   "step from the previous pose: 900 is not in [0, 50] m");
  std::string rec = "90 8.4 112 0 0 0";
  for (int i = 6; i < 30; ++i) rec += " 0";
  expectParseError([&] { parseOxts(rec + "\n", "o"); }, "o", 1, 1,
                   "lat: 90 is not in (-90, 90) deg");
  expectParseError([&] { parseOxts("49 8.4 1e300" + rec.substr(10) + "\n", "o"); }, "o", 1, 8,
                   "alt: 1e+300 is not in");
}

TEST(Plausibility, RealKittiDataPasses) {
  SLAMMOT_REQUIRE_KITTI();
  const auto root = test::kittiDir();
  for (int seq = 0; seq <= 20; ++seq) {
    char name[16];
    std::snprintf(name, sizeof(name), "%04d.txt", seq);
    EXPECT_NO_THROW(readKittiTrackingFile(root / "label_02" / name, KittiTrackingKind::kLabels))
        << name;
    EXPECT_NO_THROW(readKittiCalib(root / "calib" / name)) << name;
    EXPECT_NO_THROW(readKittiPoses(root / "poses_orbslam3_estimated" / name)) << name;
  }
  for (const auto& e :
       std::filesystem::directory_iterator(root / "reference/ab3dmot_pointrcnn_val/data"))
    EXPECT_NO_THROW(readKittiTrackingFile(e.path(), KittiTrackingKind::kResults)) << e.path();
  EXPECT_NO_THROW(readKittiCalib(root / "calib_original_format/0000.txt"));
  EXPECT_NO_THROW(readKittiPoses(root / "odometry/poses/00.txt"));
}

}  // namespace
}  // namespace slammot::eval
