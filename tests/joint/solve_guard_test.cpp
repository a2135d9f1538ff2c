// The solve guard restores the state when a solve fails, goes non-finite or is vetoed.

#include <cmath>

#include <ceres/autodiff_cost_function.h>
#include <ceres/sized_cost_function.h>
#include <gtest/gtest.h>

#include "slammot/joint/solve_guard.hpp"

namespace slammot {
namespace {

struct PullTo {
  double target;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(target);
    return true;
  }
};

/// Fine at the start, NaN once x leaves its start value: a diverging factor.
class NanAwayFromStart : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit NanAwayFromStart(double start) : start_(start) {}
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    r[0] = std::abs(p[0][0] - start_) < 1e-12 ? 1.0 : std::nan("");
    if (J != nullptr && J[0] != nullptr) J[0][0] = 1.0;
    return true;
  }

 private:
  double start_;
};

ceres::Solver::Options quiet() {
  ceres::Solver::Options o;
  o.logging_type = ceres::SILENT;
  o.max_num_iterations = 20;
  return o;
}

TEST(GuardedSolve, AcceptsAGoodSolve) {
  double x = 0.0;
  ceres::Problem p;
  p.AddResidualBlock(new ceres::AutoDiffCostFunction<PullTo, 1, 1>(new PullTo{3.0}), nullptr, &x);
  const GuardedSolveResult r = guardedSolve(quiet(), p, 1.0);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(x, 3.0, 1e-6);
  EXPECT_LE(r.final_cost, r.initial_cost);
}

TEST(GuardedSolve, NeverLeavesANonFiniteOrWorseState) {
  double x = 1.0;
  ceres::Problem p;
  p.AddResidualBlock(new NanAwayFromStart(1.0), nullptr, &x);
  p.AddResidualBlock(new ceres::AutoDiffCostFunction<PullTo, 1, 1>(new PullTo{5.0}), nullptr, &x);
  const GuardedSolveResult r = guardedSolve(quiet(), p, 1.0);
  EXPECT_TRUE(std::isfinite(x));
  EXPECT_DOUBLE_EQ(x, 1.0);  // every step went NaN: Ceres keeps the start, or the guard restores it
  (void)r;
}

TEST(GuardedSolve, RestoresWhenTheInitialEvaluationFails) {
  double x = 2.0;
  ceres::Problem p;
  p.AddResidualBlock(new NanAwayFromStart(0.0), nullptr, &x);  // NaN already at the start
  const GuardedSolveResult r = guardedSolve(quiet(), p, 1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_DOUBLE_EQ(x, 2.0);
}

TEST(GuardedSolve, VetoRestoresTheStart) {
  double x = 0.0;
  ceres::Problem p;
  p.AddResidualBlock(new ceres::AutoDiffCostFunction<PullTo, 1, 1>(new PullTo{100.0}), nullptr, &x);
  const GuardedSolveResult r = guardedSolve(
      quiet(), p, 1.0, [&]() -> std::string { return x > 10.0 ? "moved too far" : ""; });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "moved too far");
  EXPECT_DOUBLE_EQ(x, 0.0);
}

}  // namespace
}  // namespace slammot
