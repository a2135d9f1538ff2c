#pragma once
// Per-stream detector statistics (recall, precision, score/IoU rank correlation), for the profile
// table in the run report and for the emulator's tests. Works on any detection stream with ground
// truth (emulated or replayed).

#include <string>
#include <utility>
#include <vector>

#include "slammot/core/detection.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {

struct DetectorStatsConfig {
  double iou_threshold =
      0.5;  ///< 3D IoU for a detection to match a GT box (one-to-one, greedy by score).
  int min_gt_points = 1;  ///< GT objects with fewer LiDAR points are "don't care": not in the
                          ///< recall, and a detection on them is neither TP nor FP.
};

struct DetectorStats {
  int frames = 0;
  int gt_objects = 0;  ///< Eligible GT objects summed over frames.
  int true_positives = 0;
  int false_positives = 0;
  double recall = 0.0;
  double precision = 0.0;
  double fp_per_frame = 0.0;
  double spearman_conf_iou = 0.0;  ///< Over true positives: confidence vs. 3D IoU with their GT.
  double mean_tp_iou = 0.0;
  double median_tp_confidence = 0.0;
  double median_fp_confidence = 0.0;
};

class DetectorStatsAccumulator {
 public:
  explicit DetectorStatsAccumulator(DetectorStatsConfig config = {});
  /// One frame: detections in the sensor frame, GT in the world with gt.T_world_ego.
  void add(const std::vector<Detection>& detections, const GroundTruthFrame& gt);
  DetectorStats result() const;

 private:
  DetectorStatsConfig config_;
  DetectorStats counts_;
  std::vector<double> tp_confidence_;
  std::vector<double> tp_iou_;
  std::vector<double> fp_confidence_;
};

/// Spearman rank correlation (ties get their average rank); 0 for fewer than 2 pairs or no spread.
double spearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y);
double median(std::vector<double> values);

/// Markdown table, one row per (label, stats).
std::string formatDetectorStatsTable(
    const std::vector<std::pair<std::string, DetectorStats>>& rows);

}  // namespace slammot::sim
