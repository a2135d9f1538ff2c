#pragma once
// Evaluating a folder of KITTI-format tracking results against KITTI labels: AB3DMOT's 3D devkit
// tables (CLEAR MOT, optional sAMOTA sweep) and TrackEval's HOTA / Identity, per sequence and
// combined. Files are parsed once (loadKittiDataset) and evaluated for any class and threshold.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/kitti/tracking_file.hpp"
#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/hota.hpp"
#include "eval/metrics/kitti_protocol.hpp"
#include "eval/metrics/recall_sweep.hpp"

namespace slammot::eval {

struct KittiDataset {
  std::vector<std::string> sequences;
  std::vector<int> num_frames;
  std::vector<KittiTrackingSequence> gt;
  std::vector<KittiTrackingSequence> results;
};

/// `gt_dir`: a KITTI root holding label_02/ or the label_02 folder; `results_dir` holds <seq>.txt
/// or data/<seq>.txt. Sequences come from the seqmap (layout guessed from the labels when not
/// given), else from the label files. A missing result file is an error naming it. A seqmap whose
/// ranges disagree with the labels is an error, or a warning with `allow_seqmap_mismatch`
/// (seqmap_check.hpp); an empty label file is a warning (input_warnings.hpp).
KittiDataset loadKittiDataset(const std::filesystem::path& gt_dir,
                              const std::filesystem::path& results_dir,
                              const std::optional<std::filesystem::path>& seqmap,
                              std::optional<SeqmapLayout> layout = std::nullopt,
                              bool allow_seqmap_mismatch = false);

struct KittiEvalConfig {
  KittiClass cls = KittiClass::kCar;
  double threshold = 0.25;  ///< Devkit CLEAR threshold on the similarity (3D IoU).
  SimilarityConfig similarity;
  bool sweep = false;  ///< Also AB3DMOT's sAMOTA/AMOTA/AMOTP score sweep.
  bool hota = true;    ///< Also TrackEval HOTA, CLEAR and Identity.
  /// TrackEval CLEAR and Identity threshold (the reference TrackEval run used 0.25 for both).
  double trackeval_threshold = 0.25;
  /// TrackEval's KITTI preprocessing: tracker boxes matched at this similarity to an ignored GT
  /// (neighbour class, truncated, occluded) are removed.
  double trackeval_ignore_match_threshold = 0.5;
  /// TrackEval drops unmatched tracker boxes at most 25 px tall (its KITTI rule; with it the
  /// reference HOTA figures are reproduced to every printed digit).
  bool trackeval_min_height_filter = true;
};

struct KittiClassReport {
  KittiClass cls = KittiClass::kCar;
  double threshold = 0.25;
  std::vector<std::string> sequences;
  std::vector<ClearMotResult> devkit_per_sequence;
  ClearMotResult devkit;
  std::optional<RecallSweepResult> sweep;
  std::vector<HotaResult> hota_per_sequence;
  HotaResult hota;
  std::vector<ClearMotResult> trackeval_clear_per_sequence;
  ClearMotResult trackeval_clear;
  std::vector<IdentityResult> identity_per_sequence;
  IdentityResult identity;
};

KittiClassReport evaluateKittiClass(const KittiDataset& data, const KittiEvalConfig& config);

/// False when the class has no scored (non-ignored) ground-truth box: then MOTA is 1 - FP and
/// HOTA 0 by the denominators' clamping, figures that mean nothing and tables say so instead.
bool hasGroundTruth(const ClearMotResult& devkit);

/// {"class", "iou_threshold", "has_ground_truth", "combined": {...}, "sequences": [{"sequence",
/// "has_ground_truth", ...}], "sweep": {...}} where the CLEAR keys are the devkit's and
/// hota/deta/assa/idf1 TrackEval's.
nlohmann::json toJson(const KittiClassReport& report);
/// One row per sequence plus a "combined" row.
std::string toCsv(const KittiClassReport& report);
/// Human-readable table for the terminal.
std::string formatTable(const KittiClassReport& report);

}  // namespace slammot::eval
