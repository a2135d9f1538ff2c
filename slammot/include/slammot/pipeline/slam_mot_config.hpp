#pragma once
// Configuration of the whole SLAMMOT pipeline and the methods compared in every table
// (docs/method.md): the joint solve with each factor-graph tracker variant, the AB3DMOT filter on
// odometry poses, and `separate` (odometry, then conf tracking, no joint solve).

#include <optional>
#include <string_view>
#include <vector>

#include "slammot/joint/joint_config.hpp"
#include "slammot/odometry/odometry_config.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

enum class PipelineMethod {
  kConf,      ///< Joint graph + conf tracker (the paper's method).
  kConfPred,  ///< Joint graph + conf-pred tracker (Sigma_j = Gamma).
  kFg3dmot,   ///< Joint graph + FG-3DMOT tracker (no confidence).
  kAb3dmot,   ///< Odometry poses + AB3DMOT Kalman baseline (a filter: no joint solve).
  kSeparate,  ///< Odometry, then conf tracking on the odometry poses; no joint solve.
};

/// Every method, in table order (conf, conf-pred, fg3dmot, ab3dmot, separate).
const std::vector<PipelineMethod>& allPipelineMethods();
/// "conf", "conf-pred", "fg3dmot", "ab3dmot", "separate"; nullopt for anything else.
std::optional<PipelineMethod> parsePipelineMethod(std::string_view name);
std::string_view toString(PipelineMethod method);
/// True for the methods that solve the joint graph (conf, conf-pred, fg3dmot).
bool usesJointSolve(PipelineMethod method);

struct SlamMotConfig {
  PipelineMethod method = PipelineMethod::kConf;
  OdometryConfig odometry;
  TrackerConfig tracker;
  JointConfig joint;

  // Dynamic-point removal before registration (the paper's X vs X* rows). Overrides
  // odometry.remove_dynamic.
  bool remove_dynamic_points = true;
  bool dynamic_boxes_from_tracks = true;          ///< The last tracks, predicted into this scan.
  bool dynamic_boxes_from_detections = true;      ///< This frame's detections.
  double dynamic_min_detection_confidence = 0.3;  ///< Detections below do not remove points.
  double dynamic_track_min_speed_mps = 0.0;  ///< Slower tracks keep their points (0: all tracks).
};

/// Each method's documented defaults (tracker = trackerConfigFor of its tracker variant;
/// separate uses conf).
SlamMotConfig slamMotConfigFor(PipelineMethod method);

}  // namespace slammot
