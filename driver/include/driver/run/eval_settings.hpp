#pragma once
// How a run is scored: a scenario's `evaluation:` YAML block (docs/metrics.md), turned into a
// struct at the edge. Keys (all optional): iou_threshold, similarity (iou3d | iou_bev |
// center_distance), max_center_distance_m, min_points_on_object (alias min_points), max_range_m,
// view_fov_deg, max_recovery_gap, detected_iou.

#include <string>

#include "eval/metrics/mot_sequence.hpp"

namespace YAML {
class Node;
}

namespace slammot::driver {

struct EvalSettings {
  double iou_threshold = 0.5;         ///< Similarity of a true positive (CLEAR MOT, HOTA's ID map).
  eval::SimilarityConfig similarity;  ///< 3D IoU by default.
  int min_points_on_object = 5;       ///< GT objects with fewer LiDAR points are ignored.
  double max_range_m = 80.0;          ///< GT objects farther from the ego are ignored.
  /// Horizontal field scored, centred on the ego's heading [deg]: GT objects outside are ignored
  /// and tracker boxes outside are ignorable. 360 scores all round; 80 is KITTI's camera view.
  double view_fov_deg = 360.0;
  int max_recovery_gap = 20;  ///< ID recovery reported for gaps k = 1..this.
  /// BEV IoU for "this GT object was detected" when the source does not say which object each
  /// detection came from (replayed streams).
  double detected_iou = 0.1;
};

/// Parses the block; "" gives the defaults. Unknown key or bad value -> std::invalid_argument
/// naming `where` and the key.
EvalSettings evalSettingsFromYaml(const std::string& yaml_text, const std::string& where);
/// As evalSettingsFromYaml, on the block's node (undefined or null: the defaults).
EvalSettings evalSettingsFromNode(const YAML::Node& block, const std::string& where);

}  // namespace slammot::driver
