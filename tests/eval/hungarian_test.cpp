#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "eval/metrics/hungarian.hpp"

namespace slammot::eval {
namespace {

double cost(const Eigen::MatrixXd& c, const std::vector<int>& col) {
  double s = 0.0;
  for (int r = 0; r < c.rows(); ++r)
    if (col[r] >= 0) s += c(r, col[r]);
  return s;
}

// Brute force over all injections of the smaller side into the larger.
double bruteForce(const Eigen::MatrixXd& c) {
  const bool wide = c.rows() <= c.cols();
  const Eigen::MatrixXd m = wide ? c : Eigen::MatrixXd(c.transpose());
  std::vector<int> perm(m.cols());
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {
    double s = 0.0;
    for (int r = 0; r < m.rows(); ++r) s += m(r, perm[r]);
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto [r, c] : {std::pair{1, 1}, {3, 3}, {4, 4}, {2, 5}, {5, 2}, {3, 6}, {6, 4}}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd m(r, c);
      for (int i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
      const auto col = solveAssignment(m);
      ASSERT_EQ(static_cast<int>(col.size()), r);
      std::vector<int> used;
      for (int x : col)
        if (x >= 0) used.push_back(x);
      std::sort(used.begin(), used.end());
      EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "column used twice";
      EXPECT_EQ(static_cast<int>(used.size()), std::min(r, c));
      EXPECT_NEAR(cost(m, col), bruteForce(m), 1e-12);
    }
  }
}

TEST(Hungarian, EmptyAndNonFinite) {
  EXPECT_EQ(solveAssignment(Eigen::MatrixXd(3, 0)), std::vector<int>(3, -1));
  EXPECT_TRUE(solveAssignment(Eigen::MatrixXd(0, 2)).empty());
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(2, 2);
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solveAssignment(bad), std::invalid_argument);
}

}  // namespace
}  // namespace slammot::eval
