#include "eval/kitti/image_projection.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace slammot::eval {
namespace {

Eigen::Matrix<double, 3, 4> kittiP2() {
  Eigen::Matrix<double, 3, 4> P2;  // calib/0000.txt
  P2 << 721.5377, 0, 609.5593, 44.85728, 0, 721.5377, 172.854, 0.2163791, 0, 0, 1, 0.002745884;
  return P2;
}

KittiCameraBox carAt(double x, double z, double ry = 0.0) {
  KittiCameraBox b;
  b.bottom_center_rect_m = {x, 1.7, z};
  b.h_m = 1.5;
  b.w_m = 1.8;
  b.l_m = 4.2;
  b.rotation_y_rad = ry;
  return b;
}

TEST(ImageProjection, BoxAheadProjectsAroundThePrincipalPoint) {
  const auto box = projectBoxToImage(carAt(0, 20), kittiP2());
  ASSERT_TRUE(box.has_value());
  EXPECT_LT((*box)[0], 609.5);
  EXPECT_GT((*box)[2], 609.5);
  // Bottom edge at y = 1.7 m over the nearest depth 20 - 0.9 m; top at 0.2 m over the farthest.
  EXPECT_NEAR((*box)[3], 172.854 + 721.5377 * 1.7 / 19.1, 1.0);
  EXPECT_NEAR((*box)[1], 172.854 + 721.5377 * 0.2 / 20.9, 1.0);
}

TEST(ImageProjection, BehindOrOutsideGivesNothingPartlyBehindIsClipped) {
  EXPECT_FALSE(projectBoxToImage(carAt(0, -10), kittiP2()).has_value());
  EXPECT_FALSE(projectBoxToImage(carAt(200, 5), kittiP2()).has_value());  // far right of the image
  // Straddling the camera plane (beside the ego car): visible part reaches the left image border.
  const auto side = projectBoxToImage(carAt(-3, 0.5, M_PI / 2.0), kittiP2());
  ASSERT_TRUE(side.has_value());
  EXPECT_DOUBLE_EQ((*side)[0], 0.0);
  EXPECT_LE((*side)[2], 1241.0);
  EXPECT_LE((*side)[3], 374.0);
}

TEST(ImageProjection, CornersFollowTheDevkitConvention) {
  const auto c = cameraBoxCorners(carAt(1, 10, 0.0));
  // ry = 0: length along camera x, the top face at y - h.
  EXPECT_DOUBLE_EQ(c.row(0).maxCoeff(), 1 + 2.1);
  EXPECT_DOUBLE_EQ(c.row(1).minCoeff(), 1.7 - 1.5);
  EXPECT_DOUBLE_EQ(c.row(2).maxCoeff(), 10 + 0.9);
}

TEST(ImageProjection, AlphaIsRotationMinusViewingAngle) {
  // Straight ahead, alpha equals rotation_y; 45 degrees to the right, alpha = ry - pi/4.
  EXPECT_DOUBLE_EQ(observationAlpha(carAt(0, 20, 0.3)), 0.3);
  EXPECT_NEAR(observationAlpha(carAt(10, 10, 0.0)), -M_PI / 4.0, 1e-12);
  // Wrapped: ry near pi seen from the left.
  EXPECT_NEAR(observationAlpha(carAt(-10, 10, 3.0)), 3.0 + M_PI / 4.0 - 2.0 * M_PI, 1e-12);
}

}  // namespace
}  // namespace slammot::eval
