#include "eval/kitti/detections_file.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "eval/kitti/calib.hpp"
#include "kitti_test_util.hpp"
#include "slammot/core/angles.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using slammot::test::expectParseError;

const std::vector<ObjectClass> kClasses = {ObjectClass::kCar, ObjectClass::kPedestrian,
                                           ObjectClass::kCyclist};

DetectionReadOptions sigmoidOptions(int num_frames = 0) {
  DetectionReadOptions o;
  o.score_calibration = parseScoreCalibration("sigmoid");
  o.num_frames = num_frames;
  return o;
}

std::string seqName(int seq) {
  char name[8];
  std::snprintf(name, sizeof(name), "%04d", seq);
  return name;
}

TEST(KittiDetections, ReadsAllPointRcnnSequences) {
  SLAMMOT_REQUIRE_KITTI();
  const auto det_dir = test::kittiDir() / "detections/pointrcnn_val";
  std::size_t total = 0;
  for (int seq = 0; seq <= 20; ++seq) {
    const std::string s = seqName(seq);
    ASSERT_EQ(detectDetectionLayout(det_dir, s), DetectionLayout::kAb3dmot);
    const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib" / (s + ".txt"));
    const auto dets = readAb3dmotDetections(det_dir, s, calib, sigmoidOptions(), kClasses);
    for (const auto& frame : dets) {
      for (const Detection& d : frame) {
        ASSERT_GE(d.confidence, 0.0);
        ASSERT_LE(d.confidence, 1.0);
        ASSERT_TRUE(d.box_sensor.allFinite());
        ASSERT_GT(d.box_sensor.center_m.x(), 0.0) << s;  // camera field of view: ahead
      }
      total += frame.size();
    }
  }
  EXPECT_EQ(total, 80471u);  // every line of the 63 class files
}

TEST(KittiDetections, FirstCarOfSequence0ConvertsToTheLidarFrame) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  const auto dets = readAb3dmotDetections(test::kittiDir() / "detections/pointrcnn_val", "0000",
                                          calib, sigmoidOptions(154), {ObjectClass::kCar});
  ASSERT_EQ(dets.size(), 154u);
  ASSERT_FALSE(dets[0].empty());
  // 0,2,298.3125,165.1800,458.2292,293.4391,8.2981,1.9605,1.8137,4.7549,-4.5720,1.8435,13.5308,...
  const Detection& d = dets[0][0];
  EXPECT_DOUBLE_EQ(d.raw_score, 8.2981);
  EXPECT_NEAR(d.confidence, 1.0 / (1.0 + std::exp(-8.2981)), 1e-12);
  EXPECT_EQ(d.cls, ObjectClass::kCar);
  EXPECT_DOUBLE_EQ(d.box_sensor.length_m, 4.7549);
  EXPECT_NEAR(d.box_sensor.center_m.x(), 13.5308 + 0.27, 0.1);  // camera z + lever arm
  EXPECT_NEAR(d.box_sensor.center_m.y(), 4.572, 0.1);           // camera -x
  EXPECT_NEAR(d.box_sensor.yaw_rad, wrapAngle(-(-2.1125 + M_PI / 2.0)), 1e-12);
  // The recomputed 2D box agrees with the detector's own.
  const KittiCameraBox cam = kittiLidarToCamera(d.box_sensor, rectFromVelo(calib));
  const auto box2d = projectBoxToImage(cam, calib.P2);
  ASSERT_TRUE(box2d.has_value());
  EXPECT_NEAR((*box2d)[0], 298.3, 15.0);
  EXPECT_NEAR((*box2d)[3], 293.4, 15.0);
  EXPECT_NEAR(observationAlpha(cam), -1.7867, 0.01);
}

TEST(KittiDetections, IdentityCalibrationRefusesLogits) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  DetectionReadOptions o;  // identity
  const auto path = test::kittiDir() / "detections/pointrcnn_val/Car/0000.txt";
  expectParseError(
      [&] {
        readAb3dmotDetections(path.parent_path().parent_path(), "0000", calib, o,
                              {ObjectClass::kCar});
      },
      path.string(), 1, 41, "outside [0, 1]");
}

TEST(KittiDetections, WriterRoundTripsAllClasses) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0001.txt");
  const auto dets = readAb3dmotDetections(test::kittiDir() / "detections/pointrcnn_val", "0001",
                                          calib, sigmoidOptions(447), kClasses);
  test::TempDir dir("det_rt");
  DetectionWriteOptions wo;
  wo.skip_outside_image = false;
  writeAb3dmotDetections(dir.path(), "0001", dets, calib, wo);
  const auto back = readAb3dmotDetections(dir.path(), "0001", calib, sigmoidOptions(447), kClasses);
  ASSERT_EQ(back.size(), dets.size());
  for (std::size_t f = 0; f < dets.size(); ++f) {
    ASSERT_EQ(back[f].size(), dets[f].size()) << f;
    for (std::size_t i = 0; i < dets[f].size(); ++i) {
      EXPECT_EQ(back[f][i].cls, dets[f][i].cls);
      EXPECT_NEAR(back[f][i].raw_score, dets[f][i].raw_score, 1e-6);
      EXPECT_LT((back[f][i].box_sensor.center_m - dets[f][i].box_sensor.center_m).norm(), 1e-5);
      EXPECT_NEAR(angleDiff(back[f][i].box_sensor.yaw_rad, dets[f][i].box_sensor.yaw_rad), 0, 1e-5);
    }
  }
}

TEST(KittiDetections, KittiObjectLayout) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  test::TempDir dir("det_obj");
  test::writeText(
      dir.path() / "0000/000002.txt",
      "Car 0.00 0 -1.79 296.7 161.8 455.2 292.4 2.00 1.82 4.43 -4.55 1.86 13.41 -2.12 0.93\n"
      "DontCare -1 -1 -10 219.3 188.5 245.5 218.6 -1 -1 -1 -1000 -1000 -1000 -10 0\n"
      "Pedestrian 0.00 0 0.2 700 140 800 300 1.8 0.5 0.9 1.8 1.5 8.4 0.01 0.51\n");
  test::writeText(dir.path() / "0000/000004.txt", "");
  ASSERT_EQ(detectDetectionLayout(dir.path(), "0000"), DetectionLayout::kKittiObject);
  DetectionReadOptions o;  // identity: these scores are probabilities
  o.num_frames = 6;
  const auto dets = readKittiObjectDetections(dir.path(), "0000", calib, o);
  ASSERT_EQ(dets.size(), 6u);
  ASSERT_EQ(dets[2].size(), 2u);
  EXPECT_EQ(dets[2][0].cls, ObjectClass::kCar);
  EXPECT_EQ(dets[2][1].cls, ObjectClass::kPedestrian);
  EXPECT_DOUBLE_EQ(dets[2][1].confidence, 0.51);
  EXPECT_TRUE(dets[4].empty());
  test::writeText(dir.path() / "0000/000009.txt", "");
  EXPECT_THROW(readKittiObjectDetections(dir.path(), "0000", calib, o), std::runtime_error);
  EXPECT_THROW(detectDetectionLayout(dir.path(), "0007"), std::runtime_error);
}

TEST(KittiDetections, CorruptFilesAreNamedErrors) {
  const Eigen::Affine3d T = Eigen::Affine3d::Identity();
  const DetectionReadOptions o = sigmoidOptions(10);
  const std::string good =
      "0,2,298.3,165.1,458.2,293.4,8.29,1.96,1.81,4.75,-4.57,1.84,13.53,-2.11,-1.78\n";
  DetectionsPerFrame out;
  const auto parse = [&](const std::string& text) {
    out.clear();
    parseAb3dmotDetections(text, "d.txt", ObjectClass::kCar, T, o, out);
  };
  parse("");
  EXPECT_TRUE(out.empty());  // an empty class file is a sequence without detections
  parse(good);
  ASSERT_EQ(out.size(), 1u);
  expectParseError([&] { parse(good + "1,2,298.3,165.1,458.2,293.4,8.29,1.96,1.81"); }, "d.txt", 2,
                   1, "expected 15 columns, found 9");
  expectParseError(
      [&] {
        parse(good +
              "1,2,298.3,165.1,458.2,293.4,8.29,1.96,1.81,4.75,-4.57,1.84,13.53,-2.11,-1.78,7\n");
      },
      "d.txt", 2, 78, "found 16");
  expectParseError(
      [&] {
        parse("0,2,298.3,165.1,458.2,293.4,8.29,1.96,1.81,4.75,-4.57,1.84,1e3x,-2.11,-1.78\n");
      },
      "d.txt", 1, 60, "'1e3x'");
  expectParseError(
      [&] {
        parse("0,1,298.3,165.1,458.2,293.4,8.29,1.96,1.81,4.75,-4.57,1.84,13.53,-2.11,-1.78\n");
      },
      "d.txt", 1, 3, "type 1 in a Car file");
  expectParseError(
      [&] {
        parse("12,2,298.3,165.1,458.2,293.4,8.29,1.96,1.81,4.75,-4.57,1.84,13.53,-2.11,-1.78\n");
      },
      "d.txt", 1, 1, "beyond the sequence's 10 frames");
  expectParseError(
      [&] { parse("0,2,,165.1,458.2,293.4,8.29,1.96,1.81,4.75,-4.57,1.84,13.53,-2.11,-1.78\n"); },
      "d.txt", 1, 5, "empty field");
  expectParseError(
      [&] { parse("0,2,298.3,165.1,458.2,293.4,8.29,0,1.81,4.75,-4.57,1.84,13.53,-2.11,-1.78\n"); },
      "d.txt", 1, 34, "box size h: 0 is not in (0, 50] m");
  expectParseError(
      [&] {
        parseKittiObjectDetections("Tank 0 0 0 1 1 2 2 1 1 1 0 0 5 0 0.5\n", "o.txt", 0, T, o, out);
      },
      "o.txt", 1, 1, "unknown object type 'Tank'");
}

}  // namespace
}  // namespace slammot::eval
