#pragma once
// One table of physical plausibility rules shared by every KITTI reader (detections, labels,
// results, calibration, poses, oxts). A finite but absurd value (a 1e300 m box, a pose 1e300 m
// away) parses fine and then quietly corrupts the scores, so each reader checks its fields here
// and reports a violation as a KittiParseError naming the field and the rule.

#include <optional>
#include <string>

#include <Eigen/Core>

namespace slammot::eval::plausibility {

enum class Quantity {
  kBoxSize,               ///< h, w, l of a 3D box (m).
  kPosition,              ///< One coordinate of a box centre relative to the sensor (m).
  kAngle,                 ///< rotation_y, alpha, roll/pitch/yaw (rad).
  kScore,                 ///< Detector or tracker score (logit or probability).
  kImageCoordinate,       ///< 2D box corner (px).
  kFrame,                 ///< Frame index.
  kTrackId,               ///< Track id (-1: DontCare / none).
  kPoseTranslation,       ///< One coordinate of an ego pose translation (m).
  kPoseStep,              ///< Distance between consecutive ego poses (m per frame).
  kExtrinsicTranslation,  ///< One coordinate of a sensor-to-sensor translation (m).
  kFocalLength,           ///< fx, fy of a projection matrix (px).
  kLatitude,              ///< oxts latitude (deg).
  kLongitude,             ///< oxts longitude (deg).
  kAltitude,              ///< oxts altitude (m).
};

struct Rule {
  double lo;
  double hi;
  bool lo_open;  ///< lo itself is excluded.
  bool hi_open;  ///< hi itself is excluded.
  const char* unit;
  const char* why;  ///< The reason for the bound, for the error message.
};

/// The rule of a quantity (the single table, in plausibility.cpp).
const Rule& rule(Quantity q);

/// "in (0, 50] m (the longest KITTI label, a tram, is 35.2 m)" for error messages.
std::string describe(Quantity q);

/// Empty when `value` satisfies the rule, else "<value> is not <describe(q)>".
std::optional<std::string> violation(Quantity q, double value);

/// Empty when R is a proper rotation to within the files' printed precision (max |R^T R - I| <=
/// 1e-3 and det R > 0); else says which test failed. An all-zero matrix fails both.
std::optional<std::string> rotationViolation(const Eigen::Matrix3d& R);

}  // namespace slammot::eval::plausibility
