#pragma once
// Raw detector score -> calibrated confidence c_det in [0, 1] (docs/frames-and-conventions.md). The
// mapping is stated per detector in configuration; no range is ever assumed.

#include <optional>
#include <string>

namespace slammot::eval {

struct ScoreCalibration {
  enum Kind {
    kIdentity,  ///< Scores already in [0, 1] (PV-RCNN); a score outside is an input error.
    kSigmoid,   ///< c = 1 / (1 + exp(-(scale * raw + offset))), for unbounded logits (PointRCNN).
    kLinear,    ///< c = scale * raw + offset, clamped to [0, 1] (the user states the range).
  };
  Kind kind = kIdentity;
  double scale = 1.0;   ///< Slope applied to the raw score (1/score unit).
  double offset = 0.0;  ///< Added after scaling (dimensionless).

  /// c_det for `raw`; nullopt when kIdentity meets a score outside [0, 1] or raw is not finite.
  std::optional<double> apply(double raw) const;
};

/// "identity" | "sigmoid" | "sigmoid:SCALE:OFFSET" | "linear:SCALE:OFFSET"; throws
/// std::invalid_argument naming the spec otherwise.
ScoreCalibration parseScoreCalibration(const std::string& spec);
/// Inverse of parseScoreCalibration ("sigmoid:1:0").
std::string toString(const ScoreCalibration& calibration);

}  // namespace slammot::eval
