// Assignment solver against brute force on seeded random matrices.

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "slammot/tracking/hungarian.hpp"

namespace slammot {
namespace {

double bruteForce(const Eigen::MatrixXd& c) {
  const bool wide = c.rows() <= c.cols();
  const Eigen::MatrixXd a = wide ? c : Eigen::MatrixXd(c.transpose());
  std::vector<int> cols(a.cols());
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double s = 0.0;
    for (int r = 0; r < a.rows(); ++r) s += a(r, cols[r]);
    best = std::min(best, s);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 1 + trial % 6;
    const int cols = 1 + (trial / 6) % 6;
    Eigen::MatrixXd c(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) c(i, j) = std::round(u(rng) * 4.0) / 4.0;  // ties too
    const std::vector<int> a = solveAssignment(c);
    ASSERT_EQ(static_cast<int>(a.size()), rows);
    double s = 0.0;
    int assigned = 0;
    std::vector<char> used(cols, 0);
    for (int i = 0; i < rows; ++i) {
      if (a[i] < 0) continue;
      ASSERT_LT(a[i], cols);
      ASSERT_FALSE(used[a[i]]) << "column used twice";
      used[a[i]] = 1;
      s += c(i, a[i]);
      ++assigned;
    }
    EXPECT_EQ(assigned, std::min(rows, cols));
    EXPECT_NEAR(s, bruteForce(c), 1e-9) << rows << "x" << cols;
  }
}

TEST(Hungarian, EmptyInputs) {
  EXPECT_TRUE(solveAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(solveAssignment(Eigen::MatrixXd(2, 0)), std::vector<int>({-1, -1}));
}

}  // namespace
}  // namespace slammot
