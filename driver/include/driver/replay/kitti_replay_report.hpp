#pragma once
// Scoring a KITTI replay with the project's evaluator (KITTI 3D devkit CLEAR MOT + sAMOTA sweep,
// TrackEval HOTA) per method, class and 3D-IoU threshold; results.json, CSVs and the table.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/replay/kitti_replay.hpp"
#include "eval/metrics/kitti_evaluation.hpp"

namespace slammot::driver {

struct KittiReplayReportConfig {
  std::vector<double> iou_thresholds = {0.25, 0.5};  ///< Devkit 3D-IoU thresholds, all reported.
  std::vector<eval::KittiClass> classes = {eval::KittiClass::kCar, eval::KittiClass::kPedestrian,
                                           eval::KittiClass::kCyclist};
  bool sweep = true;  ///< AB3DMOT's sAMOTA / best-threshold MOTA sweep.
};

struct KittiMethodReport {
  std::string method;
  std::vector<eval::KittiClassReport> reports;  ///< classes x thresholds, in config order.
};

/// True when the root has label_02 for every replayed sequence (else nothing can be scored).
bool canEvaluateKittiReplay(const KittiReplayConfig& config, const KittiReplayResult& result);
/// Writes <out>/seqmap.txt (last-frame-index layout) and evaluates each method's result folder.
std::vector<KittiMethodReport> evaluateKittiReplay(const KittiReplayConfig& config,
                                                   const KittiReplayResult& result,
                                                   const KittiReplayReportConfig& report_config);

/// results.json (docs/results-json.md): {"command": "kitti", "version", "mode", "ego_motion",
/// "score_calibration", ..., "methods": [{"method", <Car metrics at the first threshold: mota,
/// motp, hota, deta, assa, idsw, frag, recall, precision, samota, best_mota>, "timing_ms": {...},
/// "frames", "replay_s", "ms_per_frame", "evaluations": [<per class and threshold, with
/// "sequences" and, when swept, "sweep": {"samota", ..., "points"}>]}]}.
nlohmann::json kittiReplayJson(const KittiReplayConfig& config, const KittiReplayResult& result,
                               const std::vector<KittiMethodReport>& reports);
/// One line per method, class and threshold: MOTA MOTP IDSW FRAG HOTA DetA AssA sAMOTA bestMOTA.
std::string kittiReplayTable(const std::vector<KittiMethodReport>& reports);
/// results.json, <method>/eval_<class>_iou<thr>.csv and table.txt under config.out, atomically.
void writeKittiReplayOutputs(const KittiReplayConfig& config, const KittiReplayResult& result,
                             const std::vector<KittiMethodReport>& reports);

}  // namespace slammot::driver
