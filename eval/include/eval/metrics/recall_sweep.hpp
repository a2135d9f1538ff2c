#pragma once
// AB3DMOT's averaged metrics (Weng et al., IROS 2020): CLEAR MOT re-run with the tracks whose
// mean score falls below a threshold removed, at thresholds chosen so that recall steps through
// 1/(N-1), N = 41 points; sAMOTA/AMOTA/AMOTP average sMOTA/MOTA/MOTP over those recall points
// (missing points count 0), plus the best single-threshold MOTA.

#include <vector>

#include "eval/metrics/clear_mot.hpp"

namespace slammot::eval {

struct RecallSweepConfig {
  ClearMotConfig clear;        ///< Protocol and match threshold (AB3DMOT: devkit, 3D IoU 0.25).
  int num_sample_points = 41;  ///< Recall grid 0, 1/40, ..., 1 (the first is dropped).
  /// Reproduce the state AB3DMOT's evaluator carries between its threshold runs (scores
  /// re-averaged in place each run, matched boxes never ignored again); off: each run independent.
  bool reproduce_devkit_state = true;
};

struct RecallSweepPoint {
  double score_threshold = 0.0;
  double recall = 0.0;  ///< The grid recall this threshold stands for.
  double smota = 0.0, mota = 0.0, motp = 0.0;
};

struct RecallSweepResult {
  ClearMotResult all_boxes;  ///< No score threshold.
  std::vector<RecallSweepPoint> points;
  double samota = 0.0, amota = 0.0, amotp = 0.0;
  double best_threshold = -10000.0;  ///< Mean track score at the best MOTA (-10000: none).
  ClearMotResult best;               ///< CLEAR MOT at best_threshold.
};

/// Each track's score is replaced by its mean over the sequence, as AB3DMOT's evaluator does. The
/// runs happen in AB3DMOT's order: all boxes, each threshold (rising recall), the best one.
RecallSweepResult evaluateRecallSweep(const std::vector<MotSequence>& sequences,
                                      const RecallSweepConfig& config);

/// The score thresholds and recalls AB3DMOT derives from the (mean) scores of the matched tracks
/// and the number of GT boxes (matched + missed).
void recallThresholds(std::vector<double> tp_scores, long num_gt, int num_sample_points,
                      std::vector<double>& thresholds, std::vector<double>& recalls);

}  // namespace slammot::eval
