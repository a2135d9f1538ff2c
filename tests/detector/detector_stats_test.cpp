#include <gtest/gtest.h>

#include "sim/detector/detector_stats.hpp"
#include "synthetic.hpp"

namespace slammot::sim {
namespace {

TEST(DetectorStats, SpearmanOfKnownSequences) {
  EXPECT_NEAR(spearmanCorrelation({1, 2, 3, 4, 5}, {10, 20, 30, 40, 50}), 1.0, 1e-12);
  EXPECT_NEAR(spearmanCorrelation({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}), -1.0, 1e-12);
  EXPECT_NEAR(spearmanCorrelation({1, 2, 3, 4, 5}, {1, 4, 9, 16, 100}), 1.0,
              1e-12);  // monotone, not linear
  // Hand-computed with average ranks for the tie: ranks x = 1,2,3,4; y = 1.5,1.5,3,4 -> 0.9487.
  EXPECT_NEAR(spearmanCorrelation({1, 2, 3, 4}, {7, 7, 8, 9}), 0.9486833, 1e-6);
  EXPECT_EQ(spearmanCorrelation({1}, {2}), 0.0);
  EXPECT_EQ(spearmanCorrelation({1, 2, 3}, {4, 4, 4}), 0.0);
}

TEST(DetectorStats, MedianOddEvenEmpty) {
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({}), 0.0);
}

TEST(DetectorStats, CountsTruePositivesFalsePositivesAndDontCare) {
  const Eigen::Isometry3d T = test::testEgoPose();
  GroundTruthObject a = test::carAt(1, 10.0, 0.0, 200, 1.0, T);
  GroundTruthObject b = test::carAt(2, 20.0, 1.0, 50, 1.0, T);
  GroundTruthObject hidden = test::carAt(3, 30.0, -1.0, 0, 0.0, T);  // no points: don't care
  const GroundTruthFrame gt = test::gtFrame(0, {a, b, hidden});

  auto det = [&](const GroundTruthObject& o, double dx, double conf) {
    Detection d;
    d.box_sensor = test::sensorBox(gt, o);
    d.box_sensor.center_m.x() += dx;
    d.confidence = conf;
    return d;
  };
  std::vector<Detection> dets = {
      det(a, 0.0, 0.9),   // TP, IoU 1
      det(a, 0.3, 0.95),  // matched first (higher score): TP; the exact box is then a duplicate FP
      det(b, 0.2, 0.6),   // TP
      det(hidden, 0.0, 0.5),  // on a don't-care object: neither
      det(a, 30.0, 0.2),      // nothing there: FP
  };
  DetectorStatsAccumulator acc;
  acc.add(dets, gt);
  const DetectorStats s = acc.result();
  EXPECT_EQ(s.frames, 1);
  EXPECT_EQ(s.gt_objects, 2);
  EXPECT_EQ(s.true_positives, 2);
  EXPECT_EQ(s.false_positives, 2);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.fp_per_frame, 2.0);
  EXPECT_DOUBLE_EQ(s.median_fp_confidence, 0.55);
  EXPECT_GT(s.mean_tp_iou, 0.8);
  EXPECT_LT(s.mean_tp_iou, 1.0);

  const std::string table = formatDetectorStatsTable({{"pvrcnn", s}});
  EXPECT_NE(table.find("| pvrcnn | 1 | 1.000 | 0.500 | 2.00 |"), std::string::npos) << table;
}

}  // namespace
}  // namespace slammot::sim
