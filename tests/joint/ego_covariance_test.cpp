// The ego covariance behind the NEES (ego_covariance.hpp): with marginalisation the fixed-lag
// window reports the full batch's covariance of its newest keyframe (held anchors make it
// over-confident); the odometry-only chain agrees; NEES of errors drawn from P averages 6.

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include <ceres/covariance.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/ego_pose_prior_factor.hpp"
#include "slammot/factors/odometry_factor.hpp"
#include "slammot/factors/pose_error.hpp"
#include "slammot/joint/ego_covariance.hpp"
#include "slammot/joint/ego_keyframe_window.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "synthetic_joint_sequence.hpp"

namespace slammot {
namespace {

std::vector<test::JointSequenceFrame> egoOnlySequence() {
  test::JointScenario s;
  s.frames = 60;
  s.step_bias << 0.0, 0.0, 0.0, 0.0, 0.0, 0.001;
  s.step_sigma << 0.01, 0.01, 0.0, 0.0, 0.0, 0.0005;
  s.reported_sigma << 0.03, 0.02, 0.01, 0.001, 0.002, 0.003;
  return test::makeJointSequence(s);
}

/// Covariance of the last keyframe of a batch over every keyframe (prior + odometry factors).
/// With `shuffled_storage` keyframe k lives at a shuffled slot, so the blocks' addresses do not
/// follow the order they are added in; with `ceres_covariance` ceres::Covariance computes it.
Matrix6d batchCovariance(const std::vector<test::JointSequenceFrame>& seq, const JointConfig& jc,
                         bool shuffled_storage = false, bool ceres_covariance = false) {
  std::vector<EgoPoseBlock> storage;
  for (const auto& f : seq) {
    if (f.odometry.is_keyframe) storage.push_back(toEgoPoseBlock(f.odometry.T_world_ego));
  }
  std::vector<std::size_t> slot(storage.size());
  for (std::size_t k = 0; k < slot.size(); ++k) slot[k] = k;
  if (shuffled_storage) {  // a fixed shuffle: addresses unrelated to the order of addition
    std::mt19937 shuffle_rng(5);
    std::shuffle(slot.begin(), slot.end(), shuffle_rng);
    std::vector<EgoPoseBlock> moved(storage.size());
    for (std::size_t k = 0; k < slot.size(); ++k) moved[slot[k]] = storage[k];
    storage = moved;
  }
  std::vector<EgoPoseBlock*> poses;
  for (std::size_t k = 0; k < storage.size(); ++k) poses.push_back(&storage[slot[k]]);
  ceres::Problem problem;
  std::size_t k = 0;
  for (const auto& f : seq) {
    if (!f.odometry.is_keyframe) continue;
    problem.AddParameterBlock(poses[k]->data(), kEgoPoseSize, makeEgoPoseManifold().release());
    if (k == 0) {
      problem.AddResidualBlock(
          EgoPosePriorFactor::Create(f.odometry.T_world_ego, jc.prior_sigma_translation_m,
                                     jc.prior_sigma_rotation_rad),
          nullptr, poses[0]->data());
    } else {
      const Matrix6d S = poseSqrtInformation(
          flooredOdometryCovariance(f.odometry.covariance_prevkf_kf, jc), 0.0, 0.0,
          jc.fallback_odometry_sigma_translation_m, jc.fallback_odometry_sigma_rotation_rad);
      problem.AddResidualBlock(OdometryFactor::Create(f.odometry.T_prevkf_kf, S), nullptr,
                               poses[k - 1]->data(), poses[k]->data());
    }
    ++k;
  }
  if (ceres_covariance) {
    ceres::Covariance covariance{ceres::Covariance::Options()};
    const double* last = poses.back()->data();
    const std::vector<std::pair<const double*, const double*>> blocks{{last, last}};
    EXPECT_TRUE(covariance.Compute(blocks, &problem));
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> P;
    EXPECT_TRUE(covariance.GetCovarianceBlockInTangentSpace(last, last, P.data()));
    return P;
  }
  return *egoBlockCovariance(problem, poses.back()->data());
}

Matrix6d lastWindowCovariance(const std::vector<test::JointSequenceFrame>& seq,
                              const JointConfig& jc) {
  TrackerConfig tc;
  JointBackend backend(tc, jc);
  std::optional<Matrix6d> last;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const JointStepResult r = backend.step(seq[k].odometry, {}, static_cast<int>(k));
    if (r.ego_covariance) last = r.ego_covariance;
  }
  EXPECT_TRUE(last.has_value());
  return last.value_or(Matrix6d::Zero());
}

TEST(EgoCovariance, MarginalisedWindowEqualsBatchHeldAnchorIsOverconfident) {
  const auto seq = egoOnlySequence();  // 30 keyframes, window 4
  JointConfig jc;
  jc.window_keyframes = 4;
  jc.covariance_every_n_keyframes = 1;
  jc.marginalize_ego_keyframes = true;
  const Matrix6d batch = batchCovariance(seq, jc);
  const Matrix6d marg = lastWindowCovariance(seq, jc);
  EXPECT_LT((marg - batch).norm(), 1e-6 * batch.norm()) << marg << "\n\n" << batch;
  OdometryChainCovariance chain(jc);
  std::optional<Matrix6d> chain_last;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    if (auto c = chain.add(seq[k].odometry, static_cast<int>(k), Eigen::Isometry3d::Identity()))
      chain_last = c;
  }
  ASSERT_TRUE(chain_last.has_value());
  EXPECT_LT((*chain_last - batch).norm(), 1e-6 * batch.norm());
  jc.marginalize_ego_keyframes = false;
  jc.propagate_anchor_covariance = false;
  const Matrix6d held = lastWindowCovariance(seq, jc);
  EXPECT_LT(held.trace(), 0.5 * batch.trace());  // the anchor was treated as exact
}

// Held anchor, its own covariance carried keyframe to keyframe (EgoKeyframeWindow::
// marginalCovariance): on an odometry chain the window-conditional covariance plus the anchor's
// carried rigidly is the batch marginal, to first order.
TEST(EgoCovariance, HeldAnchorWithItsCarriedCovarianceEqualsBatch) {
  const auto seq = egoOnlySequence();
  JointConfig jc;
  jc.window_keyframes = 4;
  jc.covariance_every_n_keyframes = 1;
  const Matrix6d batch = batchCovariance(seq, jc);
  const Matrix6d held = lastWindowCovariance(seq, jc);
  EXPECT_LT((held - batch).norm(), 1e-3 * batch.norm()) << held << "\n\n" << batch;
}

// ceres::Covariance orders its columns by block address, which made the joint graph's NEES differ
// in its last bits between identical runs: ours must not depend on where the blocks live, and
// must agree with Ceres.
TEST(EgoCovariance, SameBitsWhereverTheBlocksLiveAndAgreesWithCeres) {
  const auto seq = egoOnlySequence();
  JointConfig jc;
  const Matrix6d forward = batchCovariance(seq, jc);
  const Matrix6d shuffled = batchCovariance(seq, jc, true);
  EXPECT_EQ(0, std::memcmp(forward.data(), shuffled.data(), sizeof(Matrix6d))) << forward << "\n\n"
                                                                               << shuffled;
  const Matrix6d ceres = batchCovariance(seq, jc, false, true);
  EXPECT_LT((forward - ceres).norm(), 1e-9 * ceres.norm()) << forward << "\n\n" << ceres;
}

TEST(EgoCovariance, NeesOfErrorsDrawnFromTheCovarianceAveragesSix) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix6d A = Matrix6d::NullaryExpr([&]() { return g(rng); });
  const Matrix6d P = 1e-4 * (A * A.transpose() + Matrix6d::Identity());
  const Eigen::LLT<Matrix6d> llt(P);
  const Eigen::Isometry3d T_est = poseFromXyzRpy(5.0, -2.0, 0.3, 0.05, -0.02, 1.2);
  const EgoPoseBlock x = toEgoPoseBlock(T_est);
  const auto manifold = makeEgoPoseManifold();
  double sum = 0.0;
  constexpr int kN = 4000;
  for (int i = 0; i < kN; ++i) {
    const Vector6d d = llt.matrixL() * Vector6d::NullaryExpr([&]() { return g(rng); });
    EgoPoseBlock y{};
    manifold->Plus(x.data(), d.data(), y.data());
    sum += egoNees(T_est, fromEgoPoseBlock(y.data()), P);
  }
  const auto band = chiSquareMeanBand(kN);
  EXPECT_GT(sum / kN, band.first);
  EXPECT_LT(sum / kN, band.second);
  // Band against exact chi-square quantiles (scipy.stats.chi2.ppf): chi2(6) 2.5 % / 97.5 % =
  // 1.2373 / 14.449; chi2(600) / 100 = 5.3402 / 6.6977.
  EXPECT_NEAR(chiSquareMeanBand(1).first, 1.2373, 0.04);
  EXPECT_NEAR(chiSquareMeanBand(1).second, 14.449, 0.15);
  EXPECT_NEAR(chiSquareMeanBand(100).first, 5.3402, 0.005);
  EXPECT_NEAR(chiSquareMeanBand(100).second, 6.6977, 0.005);
}

}  // namespace
}  // namespace slammot
