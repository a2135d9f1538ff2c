#include "driver/run/eval_settings.hpp"

#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace slammot::driver {
namespace {

template <typename T>
T get(const YAML::Node& node, const char* key, const std::string& where) {
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": key 'evaluation." + key + "': bad value '" +
                                node[key].as<std::string>("?") + "'");
  }
}

}  // namespace

EvalSettings evalSettingsFromYaml(const std::string& yaml_text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": key 'evaluation' does not parse: " + e.what());
  }
  return evalSettingsFromNode(root, where);
}

EvalSettings evalSettingsFromNode(const YAML::Node& root, const std::string& where) {
  EvalSettings s;
  if (!root || root.IsNull()) return s;
  if (!root.IsMap()) throw std::invalid_argument(where + ": key 'evaluation' is not a mapping");
  static const std::set<std::string> known{
      "iou_threshold",        "similarity",  "max_center_distance_m",
      "min_points_on_object", "max_range_m", "max_recovery_gap",
      "detected_iou",         "min_points",  "view_fov_deg"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key))
      throw std::invalid_argument(where + ": unknown key 'evaluation." + key + "'");
  }
  if (root["iou_threshold"]) s.iou_threshold = get<double>(root, "iou_threshold", where);
  if (root["similarity"]) {
    const auto kind = get<std::string>(root, "similarity", where);
    if (kind == "iou3d")
      s.similarity.kind = eval::SimilarityKind::kIou3d;
    else if (kind == "iou_bev")
      s.similarity.kind = eval::SimilarityKind::kIouBev;
    else if (kind == "center_distance")
      s.similarity.kind = eval::SimilarityKind::kCenterDistance;
    else
      throw std::invalid_argument(where + ": key 'evaluation.similarity': '" + kind +
                                  "' (expected iou3d | iou_bev | center_distance)");
  }
  if (root["max_center_distance_m"])
    s.similarity.max_center_distance_m = get<double>(root, "max_center_distance_m", where);
  if (root["min_points_on_object"] && root["min_points"])
    throw std::invalid_argument(where +
                                ": give 'evaluation.min_points_on_object' or its alias "
                                "'evaluation.min_points', not both");
  if (root["min_points_on_object"])
    s.min_points_on_object = get<int>(root, "min_points_on_object", where);
  if (root["min_points"]) s.min_points_on_object = get<int>(root, "min_points", where);
  if (root["max_range_m"]) s.max_range_m = get<double>(root, "max_range_m", where);
  if (root["view_fov_deg"]) s.view_fov_deg = get<double>(root, "view_fov_deg", where);
  if (root["max_recovery_gap"]) s.max_recovery_gap = get<int>(root, "max_recovery_gap", where);
  if (root["detected_iou"]) s.detected_iou = get<double>(root, "detected_iou", where);
  if (!(s.iou_threshold > 0.0 && s.iou_threshold <= 1.0))
    throw std::invalid_argument(where + ": key 'evaluation.iou_threshold' must be in (0, 1]");
  if (!(s.view_fov_deg > 0.0 && s.view_fov_deg <= 360.0))
    throw std::invalid_argument(where + ": key 'evaluation.view_fov_deg' must be in (0, 360]");
  if (s.max_recovery_gap < 1)
    throw std::invalid_argument(where + ": key 'evaluation.max_recovery_gap' must be >= 1");
  return s;
}

}  // namespace slammot::driver
