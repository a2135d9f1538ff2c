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

/// The reported model without its drift and keyframe terms: the odometry's calibrated chain
/// alone, which the synthetic sequence draws its errors from; the gauge prior tight, as its own
/// uncertainty is not reported (the known-start alignment).
JointConfig chainOnly(JointConfig jc) {
  jc.covariance_scan_scale = 0.0;
  jc.covariance_turn_translation_m = jc.covariance_turn_yaw_rad = 0.0;
  jc.covariance_drift_horizontal_m = jc.covariance_drift_vertical_m = 0.0;
  jc.covariance_drift_tilt_rad = 0.0;
  jc.covariance_drift_yaw_rad = 0.0;
  jc.prior_sigma_translation_m = 1e-7;
  jc.prior_sigma_rotation_rad = 1e-8;
  return jc;
}

/// Covariance of the last keyframe of a batch over every keyframe (prior + odometry factors).
/// With `shuffled_storage` keyframe k lives at a shuffled slot, so the blocks' addresses do not
/// follow the order they are added in; with `ceres_covariance` ceres::Covariance computes it.
/// `calibrated`: the odometry factors weighted by the calibrated covariance (no floors).
Matrix6d batchCovariance(const std::vector<test::JointSequenceFrame>& seq, const JointConfig& jc,
                         bool shuffled_storage = false, bool ceres_covariance = false,
                         bool calibrated = false) {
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
          calibrated ? f.odometry.calibrated_covariance_prevkf_kf
                     : flooredOdometryCovariance(f.odometry.covariance_prevkf_kf, jc),
          0.0, 0.0, jc.fallback_odometry_sigma_translation_m,
          jc.fallback_odometry_sigma_rotation_rad);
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

JointConfig unflooredConfig() {
  JointConfig jc;
  jc.min_odometry_sigma_forward_m = jc.min_odometry_sigma_lateral_m = 1e-12;
  jc.min_odometry_sigma_vertical_m = jc.min_odometry_sigma_roll_rad = 1e-12;
  jc.min_odometry_sigma_pitch_rad = jc.min_odometry_sigma_yaw_rad = 1e-12;
  jc.max_odometry_sigma_translation_m = jc.max_odometry_sigma_rotation_rad = 0.0;  // no ceilings
  return jc;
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
  const auto seq = egoOnlySequence();             // 30 keyframes, window 4
  JointConfig jc = chainOnly(unflooredConfig());  // the solve's weights are then the model's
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
  EXPECT_LT((*chain_last - batch).norm(), 1e-6 * batch.norm()) << *chain_last;
  // The chain is weighted by the calibrated model whatever the joint graph's floors.
  JointConfig floored = jc;
  floored.min_odometry_sigma_forward_m = floored.min_odometry_sigma_lateral_m = 0.02;
  OdometryChainCovariance floored_chain{floored};
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const auto c =
        floored_chain.add(seq[k].odometry, static_cast<int>(k), Eigen::Isometry3d::Identity());
    if (c) chain_last = c;
  }
  EXPECT_LT((*chain_last - batch).norm(), 1e-6 * batch.norm());
  jc.marginalize_ego_keyframes = false;
  jc.propagate_anchor_covariance = false;
  const Matrix6d held = lastWindowCovariance(seq, jc);
  EXPECT_LT(held.trace(), 0.5 * batch.trace());  // the anchor was treated as exact
}

// Held anchor, its own covariance carried keyframe to keyframe (EgoKeyframeWindow::
// marginalCovariance): on an odometry chain the window-conditional covariance plus the anchor's
// carried rigidly is the batch marginal, to first order.
// The joint graph weights its odometry by the floored covariance but reports the sandwich under
// the calibrated model: the same as a batch weighted by the calibrated covariance.
TEST(EgoCovariance, HeldAnchorWithItsCarriedCovarianceEqualsBatch) {
  const auto seq = egoOnlySequence();
  JointConfig jc = chainOnly(JointConfig{});
  jc.window_keyframes = 4;
  jc.covariance_every_n_keyframes = 1;
  jc.min_odometry_sigma_forward_m = jc.min_odometry_sigma_lateral_m = 0.02;  // well above C
  jc.max_odometry_sigma_translation_m = 0.0;  // floors above the default ceiling
  const Matrix6d batch = batchCovariance(seq, jc, false, false, /*calibrated=*/true);
  const Matrix6d held = lastWindowCovariance(seq, jc);
  EXPECT_LT((held - batch).norm(), 1e-3 * batch.norm()) << held << "\n\n" << batch;
  const Matrix6d floored = batchCovariance(seq, jc);
  EXPECT_GT((held - floored).norm(), 0.02 * floored.norm());  // the floors are not reported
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

// Sandwich: an odometry factor whose whitened residual has covariance s I adds (s - 1) C to the
// later keyframe's covariance (C the factor's own covariance); S = I changes nothing.
TEST(EgoCovariance, SandwichScalesTheNoisyFactorsShare) {
  EgoPoseBlock x0 = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  EgoPoseBlock x1 = toEgoPoseBlock(poseFromXyzRpy(1.0, 0.2, 0.0, 0.0, 0.0, 0.1));
  Vector6d sigma;
  sigma << 0.02, 0.01, 0.005, 0.001, 0.002, 0.003;
  const Matrix6d C = sigma.cwiseAbs2().asDiagonal();
  ceres::Problem problem;
  for (double* x : {x0.data(), x1.data()})
    problem.AddParameterBlock(x, kEgoPoseSize, makeEgoPoseManifold().release());
  problem.AddResidualBlock(EgoPosePriorFactor::Create(fromEgoPoseBlock(x0.data()), 0.01, 0.001),
                           nullptr, x0.data());
  const Matrix6d L = sigma.cwiseInverse().asDiagonal();
  const ceres::ResidualBlockId odo = problem.AddResidualBlock(
      OdometryFactor::Create(fromEgoPoseBlock(x0.data()).inverse() * fromEgoPoseBlock(x1.data()),
                             L),
      nullptr, x0.data(), x1.data());
  const Matrix6d P = *egoBlockCovariances(problem, {x1.data()}).front();
  const Matrix6d same =
      *egoBlockCovariances(problem, {x1.data()}, {{odo, Matrix6d::Identity()}}).front();
  EXPECT_LT((same - P).norm(), 1e-12 * P.norm());
  const Matrix6d four =
      *egoBlockCovariances(problem, {x1.data()}, {{odo, 4.0 * Matrix6d::Identity()}}).front();
  // The factor's error is in the later keyframe's frame; the block's tangent is world-frame
  // translation and half-angle rotation, rotated by the later keyframe's attitude.
  const Eigen::Matrix3d R = fromEgoPoseBlock(x1.data()).linear();
  Matrix6d B = Matrix6d::Zero();
  B.topLeftCorner<3, 3>() = R;
  B.bottomRightCorner<3, 3>() = 0.5 * R;
  const Matrix6d expected = 3.0 * B * C * B.transpose();
  EXPECT_LT((four - P - expected).norm(), 1e-6 * expected.norm()) << (four - P) << "\n\n"
                                                                  << expected;
}

// The factors the noise does not list (the joint graph's object factors) have whitened residual
// covariance c I: a block that only they constrain gets c times its covariance.
TEST(EgoCovariance, UnlistedFactorsScaleByTheirNoise) {
  EgoPoseBlock x0 = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  EgoPoseBlock x1 = toEgoPoseBlock(poseFromXyzRpy(1.0, 0.2, 0.0, 0.0, 0.0, 0.1));
  ceres::Problem problem;
  for (double* x : {x0.data(), x1.data()})
    problem.AddParameterBlock(x, kEgoPoseSize, makeEgoPoseManifold().release());
  const ceres::ResidualBlockId prior = problem.AddResidualBlock(
      EgoPosePriorFactor::Create(fromEgoPoseBlock(x0.data()), 0.01, 0.001), nullptr, x0.data());
  problem.AddResidualBlock(EgoPosePriorFactor::Create(fromEgoPoseBlock(x1.data()), 0.02, 0.003),
                           nullptr, x1.data());
  const auto one = egoBlockCovariances(problem, {x0.data(), x1.data()});
  const auto quarter =
      egoBlockCovariances(problem, {x0.data(), x1.data()}, {{prior, Matrix6d::Identity()}}, 0.25);
  EXPECT_LT((*quarter[1] - 0.25 * *one[1]).norm(), 1e-12 * one[1]->norm());
  EXPECT_LT((*quarter[0] - *one[0]).norm(), 1e-12 * one[0]->norm());  // listed: S = I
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
