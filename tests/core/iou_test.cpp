#include "slammot/core/iou.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "test_boxes.hpp"

namespace slammot {
namespace {

using test::makeBox;

TEST(Iou, IdenticalBoxesGiveOne) {
  const Box3 a = makeBox(3, 4, 1, 4.5, 1.8, 1.5, 0.4);
  EXPECT_NEAR(iou3d(a, a), 1.0, 1e-12);
  EXPECT_NEAR(iouBev(a, a), 1.0, 1e-12);
}

TEST(Iou, DisjointBoxesGiveZero) {
  EXPECT_EQ(iou3d(makeBox(0, 0, 0, 2, 2, 2, 0), makeBox(10, 0, 0, 2, 2, 2, 0)), 0.0);
  // Overlapping in BEV, apart in height.
  EXPECT_EQ(iou3d(makeBox(0, 0, 0, 2, 2, 2, 0), makeBox(0, 0, 3, 2, 2, 2, 0)), 0.0);
}

TEST(Iou, HalfOverlapIsOneThird) {
  // Shifted by half the length: intersection = half a box, union = 1.5 boxes.
  const Box3 a = makeBox(0, 0, 0, 2, 2, 2, 0);
  const Box3 b = makeBox(1, 0, 0, 2, 2, 2, 0);
  EXPECT_NEAR(iou3d(a, b), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(iouBev(a, b), 1.0 / 3.0, 1e-12);
  // Half overlap in height only.
  EXPECT_NEAR(iou3d(a, makeBox(0, 0, 1, 2, 2, 2, 0)), 1.0 / 3.0, 1e-12);
}

TEST(Iou, SquareRotatedNinetyDegreesIsItself) {
  const Box3 a = makeBox(0, 0, 0, 2, 2, 1, 0);
  EXPECT_NEAR(iou3d(a, makeBox(0, 0, 0, 2, 2, 1, M_PI / 2)), 1.0, 1e-12);
}

TEST(Iou, RectangleCrossedWithItsRotation) {
  // 4x2 and the same rotated 90 deg: intersection 2x2 = 4, union 8 + 8 - 4 = 12.
  const Box3 a = makeBox(0, 0, 0, 4, 2, 1, 0);
  const Box3 b = makeBox(0, 0, 0, 4, 2, 1, M_PI / 2);
  EXPECT_NEAR(iouBev(a, b), 4.0 / 12.0, 1e-12);
  EXPECT_NEAR(iou3d(a, b), 4.0 / 12.0, 1e-12);
}

TEST(Iou, SquareRotatedFortyFiveDegrees) {
  // Unit-area square and its 45 deg rotation: the octagon has area 2(sqrt2 - 1) for side 1.
  const Box3 a = makeBox(0, 0, 0, 1, 1, 1, 0);
  const Box3 b = makeBox(0, 0, 0, 1, 1, 1, M_PI / 4);
  const double inter = 2.0 * (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(intersectionAreaBev(a, b), inter, 1e-12);
  EXPECT_NEAR(iouBev(a, b), inter / (2.0 - inter), 1e-12);
}

TEST(Iou, ContainedBoxIsVolumeRatio) {
  const Box3 big = makeBox(0, 0, 0, 4, 4, 4, 0.3);
  const Box3 small = makeBox(0, 0, 0, 2, 2, 2, 1.1);
  EXPECT_NEAR(iou3d(big, small), 8.0 / 64.0, 1e-12);
}

TEST(Iou, SymmetricInArguments) {
  const Box3 a = makeBox(0.3, -0.2, 0.1, 4.2, 1.7, 1.5, 0.3);
  const Box3 b = makeBox(0.9, 0.4, -0.1, 4.6, 1.9, 1.4, -0.5);
  EXPECT_NEAR(iou3d(a, b), iou3d(b, a), 1e-12);
  EXPECT_GT(iou3d(a, b), 0.0);
  EXPECT_LT(iou3d(a, b), 1.0);
}

}  // namespace
}  // namespace slammot
