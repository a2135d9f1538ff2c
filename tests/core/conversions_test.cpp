#include "slammot/core/conversions.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace slammot {
namespace {

TEST(SumoConversion, HeadingEastAtTen) {
  SumoVehiclePose p;
  p.front_bumper_m = {10.0, 0.0, 0.0};
  p.angle_deg = 90.0;
  p.length_m = 5.0;
  p.height_m = 1.5;
  const Box3 b = sumoToBox(p);
  EXPECT_NEAR(b.center_m.x(), 7.5, 1e-12);
  EXPECT_NEAR(b.center_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(b.center_m.z(), 0.75, 1e-12);
  EXPECT_NEAR(b.yaw_rad, 0.0, 1e-12);
}

TEST(SumoConversion, HeadingNorthAndWest) {
  SumoVehiclePose p;
  p.front_bumper_m = {0.0, 10.0, 0.0};
  p.angle_deg = 0.0;
  p.length_m = 4.0;
  Box3 b = sumoToBox(p);
  EXPECT_NEAR(b.center_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.center_m.y(), 8.0, 1e-12);
  EXPECT_NEAR(b.yaw_rad, M_PI / 2.0, 1e-12);
  p.angle_deg = 270.0;  // west
  b = sumoToBox(p);
  EXPECT_NEAR(b.center_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(b.center_m.y(), 10.0, 1e-12);
  EXPECT_NEAR(std::abs(b.yaw_rad), M_PI, 1e-12);
}

TEST(SumoConversion, SlopeLowersCentre) {
  SumoVehiclePose p;
  p.front_bumper_m = {10.0, 0.0, 5.0};
  p.angle_deg = 90.0;
  p.slope_deg = std::atan(0.05) * 180.0 / M_PI;
  p.length_m = 5.0;
  p.height_m = 1.5;
  const Box3 b = sumoToBox(p);
  const double s = std::sin(std::atan(0.05));
  EXPECT_NEAR(b.center_m.z(), 5.0 - s * 2.5 + 0.75, 1e-12);
  EXPECT_NEAR(b.center_m.x(), 10.0 - 2.5 * std::cos(std::atan(0.05)), 1e-12);
}

TEST(SumoConversion, AngleToYaw) {
  EXPECT_NEAR(sumoAngleToEnuYaw(90.0), 0.0, 1e-12);
  EXPECT_NEAR(sumoAngleToEnuYaw(0.0), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(sumoAngleToEnuYaw(180.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(sumoAngleToEnuYaw(45.0), M_PI / 4.0, 1e-12);
}

// Calibration of KITTI tracking sequence 0000 (the numbers in ../shared/kitti/calib/0000.txt).
Eigen::Affine3d seq0000RectFromVelo() {
  Eigen::Matrix3d R;
  R << 9.999239e-01, 9.837760e-03, -7.445048e-03, -9.869795e-03, 9.999421e-01, -4.278459e-03,
      7.402527e-03, 4.351614e-03, 9.999631e-01;
  Eigen::Matrix<double, 3, 4> Tr;
  Tr << 7.533745e-03, -9.999714e-01, -6.166020e-04, -4.069766e-03, 1.480249e-02, 7.280733e-04,
      -9.998902e-01, -7.631618e-02, 9.998621e-01, 7.523790e-03, 1.480755e-02, -2.717806e-01;
  return kittiRectFromVelo(R, Tr);
}

TEST(KittiConversion, AxisPermutationOfTheRig) {
  const auto T = seq0000RectFromVelo();
  // A point 10 m ahead of the LiDAR is ~10 m along the camera's z (forward).
  const Eigen::Vector3d p = T * Eigen::Vector3d(10.0, 0.0, 0.0);
  EXPECT_NEAR(p.z(), 10.0 - 0.27, 0.1);
  EXPECT_NEAR(p.x(), 0.0, 0.2);
  // Up in the LiDAR is -y in the camera.
  const Eigen::Vector3d up = T.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(up.y(), -1.0, 1e-3);
}

TEST(KittiConversion, RealLabelRowRoundTrip) {
  // Row 3 of label_02/0000.txt: "0 0 Van 0 0 -1.793451 ... 2.000000 1.823255 4.433886 -4.552284
  // 1.858523 13.410495 -2.115488". Read from the shared folder when present, else the literal.
  std::string row =
      "0 0 Van 0 0 -1.793451 296.744956 161.752147 455.226042 292.372804 "
      "2.000000 1.823255 4.433886 -4.552284 1.858523 13.410495 -2.115488";
  const auto path = slammot::test::kittiDir() / "label_02" / "0000.txt";
  if (std::ifstream in(path); in) {
    std::string line;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) row = line;
  }
  std::istringstream ss(row);
  int frame = 0, track = 0, trunc = 0, occ = 0;
  std::string type;
  double alpha, x1, y1, x2, y2;
  KittiCameraBox cam;
  ss >> frame >> track >> type >> trunc >> occ >> alpha >> x1 >> y1 >> x2 >> y2 >> cam.h_m >>
      cam.w_m >> cam.l_m >> cam.bottom_center_rect_m.x() >> cam.bottom_center_rect_m.y() >>
      cam.bottom_center_rect_m.z() >> cam.rotation_y_rad;
  ASSERT_TRUE(ss) << row;
  EXPECT_EQ(type, "Van");

  const auto T = seq0000RectFromVelo();
  const Box3 velo = kittiCameraToLidar(cam, T);
  // 13.4 m ahead, 4.5 m to the left, centre about 1.73 - 1.86 + 1.0 m up: checks of the frame.
  EXPECT_NEAR(velo.center_m.x(), 13.41 + 0.27, 0.3);
  EXPECT_NEAR(velo.center_m.y(), 4.55, 0.3);
  // Bottom z from Tr's second row by hand: 0.0148 * 13.7 - 0.0763 - 1.8585 = -1.73; centre +h/2.
  EXPECT_NEAR(velo.center_m.z(), -1.73 + 1.0, 0.05);
  EXPECT_NEAR(velo.yaw_rad, -(-2.115488 + M_PI / 2.0), 1e-12);
  EXPECT_DOUBLE_EQ(velo.length_m, cam.l_m);

  const KittiCameraBox back = kittiLidarToCamera(velo, T);
  EXPECT_NEAR((back.bottom_center_rect_m - cam.bottom_center_rect_m).norm(), 0.0, 1e-9);
  EXPECT_NEAR(back.rotation_y_rad, cam.rotation_y_rad, 1e-9);
  EXPECT_NEAR(back.h_m, cam.h_m, 1e-12);
  EXPECT_NEAR(back.w_m, cam.w_m, 1e-12);
  EXPECT_NEAR(back.l_m, cam.l_m, 1e-12);
}

TEST(KittiConversion, YawConventionOnAxes) {
  const Eigen::Affine3d T = Eigen::Affine3d::Identity();
  KittiCameraBox cam;
  cam.rotation_y_rad = -M_PI / 2.0;  // facing camera +x (right) -> yaw 0 in this convention
  EXPECT_NEAR(kittiCameraToLidar(cam, T).yaw_rad, 0.0, 1e-12);
  cam.rotation_y_rad = 0.0;
  EXPECT_NEAR(kittiCameraToLidar(cam, T).yaw_rad, -M_PI / 2.0, 1e-12);
}

}  // namespace
}  // namespace slammot
