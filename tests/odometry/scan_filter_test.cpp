// Range/NaN selection and the dynamic-box filter, against Box3::contains point by point.

#include "slammot/odometry/scan_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace slammot {
namespace {

TEST(SelectValidPoints, DropsNonFiniteAndOutOfRange) {
  PointCloud cloud;
  cloud.xyz_m = {{1.0f, 0.0f, 0.0f},     {5.0f, 0.0f, 0.0f},   {NAN, 0.0f, 0.0f},
                 {0.0f, INFINITY, 0.0f}, {0.0f, 0.0f, 150.0f}, {0.0f, -3.0f, 4.0f}};
  std::vector<int> idx;
  selectValidPoints(cloud, 2.0, 100.0, &idx);
  EXPECT_EQ(idx, (std::vector<int>{1, 5}));
}

TEST(BoxSetFilter, MaskEqualsBox3ContainsWithMargin) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Box3> boxes;
  for (int k = 0; k < 6; ++k) {
    Box3 b;
    b.center_m = {10.0 * u(rng), 10.0 * u(rng), 0.5 * u(rng)};
    b.length_m = 4.0 + u(rng);
    b.width_m = 1.8 + 0.2 * u(rng);
    b.height_m = 1.5;
    b.yaw_rad = 3.0 * u(rng);
    boxes.push_back(b);
  }
  Box3 bad;
  bad.center_m = {NAN, 0.0, 0.0};
  boxes.push_back(bad);  // non-finite boxes never match
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i) {
    pts.emplace_back(static_cast<float>(12.0 * u(rng)), static_cast<float>(12.0 * u(rng)),
                     static_cast<float>(1.5 * u(rng)));
  }
  for (const double margin : {0.0, 0.3}) {
    const auto mask = pointsInBoxesMask(pts, boxes, margin);
    int inside = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      bool expected = false;
      for (const Box3& b : boxes)
        expected = expected || (b.allFinite() && b.contains(pts[i].cast<double>(), margin));
      ASSERT_EQ(mask[i] != 0, expected) << "point " << i << " margin " << margin;
      inside += expected ? 1 : 0;
    }
    EXPECT_GT(inside, 500);  // the test exercises both outcomes
    EXPECT_LT(inside, 19500);
  }
}

TEST(BoxSetFilter, EmptyBoxSetKeepsEverything) {
  const auto mask = pointsInBoxesMask({{0.0f, 0.0f, 0.0f}}, {}, 0.3);
  EXPECT_EQ(mask, (std::vector<std::uint8_t>{0}));
}

}  // namespace
}  // namespace slammot
