// The reported ego covariance's model (ego_covariance_model.hpp): the map's drift composed over the
// keyframes equals the batch of a chain weighted by the same increments, and a keyframe's own
// term (its scan, its turn) stays with it.

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/joint/ego_covariance.hpp"
#include "slammot/joint/ego_covariance_model.hpp"

namespace slammot {
namespace {

JointConfig driftConfig() {
  JointConfig c;
  c.covariance_every_n_keyframes = 1;
  c.covariance_scan_scale = 0.5;
  c.covariance_drift_horizontal_m = 0.01;
  c.covariance_drift_vertical_m = 0.002;
  c.covariance_drift_tilt_rad = 1e-4;
  c.covariance_drift_yaw_rad = 3e-4;
  c.covariance_turn_translation_m = 0.05;
  c.covariance_turn_yaw_rad = 2e-3;
  c.prior_sigma_translation_m = 1e-7;  // the chain starts exactly known, as the model's
  c.prior_sigma_rotation_rad = 1e-8;
  return c;
}

/// Keyframes 1.5 m apart on a left turn; every one registered with the same s^2 H^-1, and the
/// odometry's calibrated step covariance the same on every step.
std::vector<OdometryResult> turningKeyframes() {
  std::vector<OdometryResult> out;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 12; ++k) {
    const Eigen::Isometry3d step = poseFromXyzRpy(1.5, 0.05, 0.01, 0.002, -0.001, 0.08);
    OdometryResult o;
    o.stamp_s = 0.1 * k;
    o.converged = true;
    o.status = OdometryStatus::kOk;
    o.is_keyframe = true;
    o.keyframe_index = k;
    o.T_prevkf_kf = k == 0 ? Eigen::Isometry3d::Identity() : step;
    if (k > 0) T = T * step;
    o.T_world_ego = T;
    Vector6d odo;
    odo << 2e-3, 1e-3, 1e-3, 1e-5, 2e-5, 3e-5;
    o.calibrated_covariance_prevkf_kf =
        k == 0 ? Matrix6d::Zero() : Matrix6d(odo.cwiseAbs2().asDiagonal());
    Vector6d s;
    s << 0.004, 0.003, 0.002, 2e-4, 1e-4, 3e-4;
    o.registration_covariance = s.cwiseAbs2().asDiagonal();
    out.push_back(o);
  }
  return out;
}

TEST(EgoCovarianceModel, DriftGrowsWithDistanceAndAddsTheOdometrysStep) {
  JointConfig c;
  c.covariance_drift_horizontal_m = 0.1;
  c.covariance_drift_vertical_m = 0.2;
  c.covariance_drift_tilt_rad = 0.01;
  c.covariance_drift_yaw_rad = 0.02;
  const Eigen::Isometry3d step = poseFromXyzRpy(3.0, 4.0, 0.0, 0.0, 0.0, 0.2);
  const Matrix6d odo = 1e-6 * Matrix6d::Identity();
  const Matrix6d Q = driftIncrement(c, step, odo);
  Vector6d expected;
  expected << 0.05, 0.05, 0.2, 5e-4, 5e-4, 2e-3;
  EXPECT_LT((Q.diagonal() - expected - odo.diagonal()).norm(), 1e-12) << Q.diagonal().transpose();
  EXPECT_EQ(Q.norm(), Q.diagonal().norm());
  const Matrix6d nan = Matrix6d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ((driftIncrement(c, step, nan) - driftIncrement(c, step, Matrix6d::Zero())).norm(), 0.0);
}

// The keyframe's own term: the turn of its step on the horizontal translation and yaw, plus its
// scaled s^2 H^-1, both in its ego frame.
TEST(EgoCovarianceModel, KeyframeTermIsTheScanAndTheTurn) {
  JointConfig c;
  c.covariance_scan_scale = 2.0;
  c.covariance_turn_translation_m = 0.3;
  c.covariance_turn_yaw_rad = 0.01;
  const Eigen::Isometry3d step = poseFromXyzRpy(1.0, 0.0, 0.0, 0.0, 0.0, 0.2);
  const Eigen::Isometry3d T = poseFromXyzRpy(5.0, 1.0, 0.0, 0.0, 0.0, 0.7);
  const Matrix6d R = 1e-6 * Matrix6d::Identity();
  Vector6d turn;
  turn << 0.09 * 0.2, 0.09 * 0.2, 0.0, 0.0, 0.0, 1e-4 * 0.2;
  const Matrix6d expected = egoToBlockTangent(Matrix6d(turn.asDiagonal()) + 2.0 * R, T);
  EXPECT_LT((keyframeCovarianceTerm(c, R, step, T) - expected).norm(), 1e-15);
  // The block tangent's rotation is half the angle: a quarter of the variance.
  EXPECT_NEAR(expected(5, 5), 0.25 * (1e-4 * 0.2 + 2e-6), 1e-15);
}

// D_k composed in closed form is the marginal of a batch over the chain whose odometry factors
// carry the same increments (OdometryChainCovariance, through Ceres): adjoints and the block
// tangent agree.
TEST(EgoCovarianceModel, DriftChainEqualsTheBatchOfItsIncrements) {
  JointConfig c = driftConfig();
  c.covariance_scan_scale = 0.0;
  c.covariance_turn_translation_m = c.covariance_turn_yaw_rad = 0.0;
  MapReferencedCovariance model(c);
  OdometryChainCovariance batch(c);
  int compared = 0;
  for (const OdometryResult& o : turningKeyframes()) {
    OdometryResult as_batch = o;  // the batch weights each step by the model's increment
    if (o.keyframe_index > 0)
      as_batch.calibrated_covariance_prevkf_kf =
          driftIncrement(c, o.T_prevkf_kf, o.calibrated_covariance_prevkf_kf);
    const auto p = model.add(o);
    const auto b = batch.add(as_batch, o.keyframe_index, Eigen::Isometry3d::Identity());
    ASSERT_EQ(p.has_value(), b.has_value());
    if (!p || o.keyframe_index == 0) continue;
    EXPECT_LT((*p - *b).norm(), 1e-6 * b->norm()) << *p << "\n\n" << *b;
    ++compared;
  }
  EXPECT_EQ(compared, 11);
}

// A scan that registered badly widens its own keyframe's covariance only: the next keyframe,
// registered against the same map, does not inherit it.
TEST(EgoCovarianceModel, TheScanTermStaysWithItsKeyframe) {
  const JointConfig c = driftConfig();
  std::vector<OdometryResult> seq = turningKeyframes();
  MapReferencedCovariance plain(c);
  std::vector<Matrix6d> before;
  for (const OdometryResult& o : seq) before.push_back(*plain.add(o));
  seq[5].registration_covariance *= 400.0;  // a scan with few inliers
  MapReferencedCovariance widened(c);
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const Matrix6d P = *widened.add(seq[k]);
    if (k != 5) {
      EXPECT_EQ((P - before[k]).norm(), 0.0) << k;
      continue;
    }
    const Matrix6d added =
        egoToBlockTangent(c.covariance_scan_scale * 399.0 / 400.0 * seq[k].registration_covariance,
                          seq[k].T_world_ego);
    EXPECT_LT((P - before[k] - added).norm(), 1e-9 * added.norm());
  }
}

TEST(EgoCovarianceModel, ReportsOnDueKeyframesOnly) {
  JointConfig c = driftConfig();
  c.covariance_every_n_keyframes = 4;
  MapReferencedCovariance model(c);
  std::vector<int> due;
  for (const OdometryResult& o : turningKeyframes())
    if (model.add(o)) due.push_back(o.keyframe_index);
  EXPECT_EQ(due, (std::vector<int>{0, 4, 8}));
  OdometryResult not_keyframe = turningKeyframes()[0];
  not_keyframe.is_keyframe = false;
  EXPECT_FALSE(MapReferencedCovariance(driftConfig()).add(not_keyframe).has_value());
}

TEST(EgoCovarianceModel, InvalidSettingsNameTheirKey) {
  const std::vector<std::pair<double JointConfig::*, std::string>> keys{
      {&JointConfig::covariance_scan_scale, "covariance_scan_scale"},
      {&JointConfig::covariance_drift_horizontal_m, "covariance_drift_horizontal_m"},
      {&JointConfig::covariance_drift_vertical_m, "covariance_drift_vertical_m"},
      {&JointConfig::covariance_drift_tilt_rad, "covariance_drift_tilt_rad"},
      {&JointConfig::covariance_drift_yaw_rad, "covariance_drift_yaw_rad"},
      {&JointConfig::covariance_turn_translation_m, "covariance_turn_translation_m"},
      {&JointConfig::covariance_turn_yaw_rad, "covariance_turn_yaw_rad"},
      {&JointConfig::covariance_object_noise_scale, "covariance_object_noise_scale"}};
  for (const auto& [field, name] : keys) {
    for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
      JointConfig c;
      c.*field = bad;
      try {
        validateJointConfig(c);
        ADD_FAILURE() << name << " = " << bad << " accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("JointConfig." + name), std::string::npos) << e.what();
      }
    }
  }
  JointConfig zero;
  zero.covariance_object_noise_scale = 0.0;  // the object factors cannot be noiseless
  EXPECT_THROW(validateJointConfig(zero), std::invalid_argument);
}

}  // namespace
}  // namespace slammot
