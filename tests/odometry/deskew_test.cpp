// Deskew against the exact per-point transform, and the degenerate cases that must copy.

#include "slammot/odometry/deskew.hpp"

#include <gtest/gtest.h>

#include <random>

namespace slammot {
namespace {

TEST(Deskew, MatchesExactConstantVelocityTransform) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-50.0f, 50.0f);
  std::uniform_real_distribution<float> ut(0.0f, 0.1f);
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> times;
  std::vector<int> idx;
  for (int i = 0; i < 2000; ++i) {
    pts.emplace_back(u(rng), u(rng), 0.05f * u(rng));
    times.push_back(ut(rng));
    if (i % 2 == 0) idx.push_back(i);
  }
  Vector6d twist;
  twist << 20.0, 0.5, 0.1, 0.01, -0.02, 0.6;  // 72 km/h, 34 deg/s yaw
  for (const double t_ref : {0.0, 0.05}) {
    std::vector<Eigen::Vector3f> out;
    deskewPoints(pts, idx, times, twist, t_ref, &out);
    ASSERT_EQ(out.size(), idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(idx[k]);
      const Eigen::Vector3d exact = expSE3(twist * (times[i] - t_ref)) * pts[i].cast<double>();
      EXPECT_LT((out[k].cast<double>() - exact).norm(), 3e-3) << k;
    }
  }
}

TEST(Deskew, CopiesWithoutTimesOrMotion) {
  const std::vector<Eigen::Vector3f> pts = {{1.0f, 2.0f, 3.0f}, {4.0f, 5.0f, 6.0f}};
  Vector6d twist;
  twist << 10.0, 0, 0, 0, 0, 0;
  std::vector<Eigen::Vector3f> out;
  deskewPoints(pts, {1}, {}, twist, 0.0, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], pts[1]);
  deskewPoints(pts, {0, 1}, {0.0f, 0.1f}, Vector6d::Zero(), 0.0, &out);
  EXPECT_EQ(out[1], pts[1]);
  deskewPoints(pts, {0, 1}, {NAN, 0.1f}, twist, 0.0, &out);
  EXPECT_EQ(out[0], pts[0]);
  EXPECT_NEAR(out[1].x(), 5.0f, 1e-3f);
}

}  // namespace
}  // namespace slammot
