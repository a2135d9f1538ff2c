// Prediction confidence (Eq. 1, 7) and detection covariance Sigma_j = Gamma (1 - c_det) beta.

#include <cmath>

#include <gtest/gtest.h>

#include "slammot/tracking/detection_covariance.hpp"
#include "slammot/tracking/prediction_confidence.hpp"

namespace slammot {
namespace {

TEST(PredictionConfidence, AfterNMissesIsOneMinusAlphaToTheN) {
  const double alpha = 0.03;
  double c = kNewTrackConfidence;
  for (int n = 1; n <= 20; ++n) {
    c = predictConfidence(c, alpha);
    EXPECT_NEAR(c, std::pow(1.0 - alpha, n), 1e-12) << n;
  }
}

TEST(PredictionConfidence, SteadyMatchesTendToTheDetectionConfidence) {
  double c = 1.0;
  for (int k = 0; k < 400; ++k) c = matchedConfidence(predictConfidence(c, 0.03), 0.7, 0.03);
  EXPECT_NEAR(c, 0.7, 1e-4);
  EXPECT_NEAR(matchedConfidence(0.5, 2.0, 0.1), 0.6, 1e-12);  // c_det clamped to 1
}

TEST(DetectionCovariance, ScaleIsOneMinusConfidenceTimesBetaClamped) {
  TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  EXPECT_NEAR(detectionCovarianceScale(c.confidence, 0.9), 8.0, 1e-12);
  EXPECT_NEAR(detectionCovarianceScale(c.confidence, 0.5), 40.0, 1e-12);
  EXPECT_NEAR(detectionCovarianceScale(c.confidence, 0.0), 80.0, 1e-12);
  EXPECT_NEAR(detectionCovarianceScale(c.confidence, 0.9999), c.confidence.min_covariance_scale,
              1e-12);
  EXPECT_NEAR(detectionCovarianceScale(c.confidence, -3.0), 80.0, 1e-12);
  const TrackerConfig pred = trackerConfigFor(TrackerMethod::kConfPred);
  EXPECT_DOUBLE_EQ(detectionCovarianceScale(pred.confidence, 0.3), 1.0);  // Sigma_j = Gamma
}

TEST(DetectionCovariance, BaseCovarianceIsAlignedWithTheRay) {
  DetectionNoiseConfig n;
  n.sigma_along_ray_m = 0.4;
  n.sigma_across_ray_m = 0.1;
  const Eigen::Matrix4d ahead = detectorBaseCovariance(n, {20.0, 0.0, 0.0});
  EXPECT_NEAR(ahead(0, 0), 0.16, 1e-12);
  EXPECT_NEAR(ahead(1, 1), 0.01, 1e-12);
  const Eigen::Matrix4d left = detectorBaseCovariance(n, {0.0, 15.0, 1.0});
  EXPECT_NEAR(left(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(left(1, 1), 0.16, 1e-12);
  EXPECT_NEAR(left(0, 1), 0.0, 1e-12);
  const Eigen::Matrix4d diag = detectorBaseCovariance(n, {10.0, 10.0, 0.0});
  EXPECT_NEAR(diag(0, 1), 0.5 * (0.16 - 0.01), 1e-12);
  const TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  EXPECT_TRUE(
      detectionCovariance(c, ObjectClass::kCar, {10, 0, 0}, 0.9)
          .isApprox(detectorBaseCovariance(c.classes.car.detection_noise, {10, 0, 0}) * 8.0));
}

TEST(TrackerMethods, NamesRoundTripAndPresetsDiffer) {
  for (auto m : {TrackerMethod::kConf, TrackerMethod::kConfPred, TrackerMethod::kFg3dmot,
                 TrackerMethod::kAb3dmot}) {
    EXPECT_EQ(parseTrackerMethod(toString(m)), m);
  }
  EXPECT_FALSE(parseTrackerMethod("Conf").has_value());
  EXPECT_FALSE(parseTrackerMethod("").has_value());
  const auto conf = trackerConfigFor(TrackerMethod::kConf);
  EXPECT_TRUE(conf.confidence.use_prediction_confidence &&
              conf.confidence.use_detection_covariance);
  EXPECT_DOUBLE_EQ(conf.confidence.alpha, 0.03);
  EXPECT_DOUBLE_EQ(conf.confidence.beta, 80.0);
  EXPECT_DOUBLE_EQ(conf.gate.gate_sigma, 6.5);
  EXPECT_EQ(conf.classes.car.max_missed_frames, 12);
  const auto pred = trackerConfigFor(TrackerMethod::kConfPred);
  EXPECT_TRUE(pred.confidence.use_prediction_confidence &&
              !pred.confidence.use_detection_covariance);
  const auto fg = trackerConfigFor(TrackerMethod::kFg3dmot);
  EXPECT_FALSE(fg.confidence.use_prediction_confidence || fg.confidence.use_detection_covariance ||
               fg.confidence.weight_by_detection_confidence);
  const auto ab = trackerConfigFor(TrackerMethod::kAb3dmot);
  EXPECT_EQ(ab.ab3dmot.min_hits, 3);
  EXPECT_EQ(ab.ab3dmot.max_age_frames, 2);
  EXPECT_DOUBLE_EQ(ab.ab3dmot.iou_threshold, 0.01);
}

}  // namespace
}  // namespace slammot
