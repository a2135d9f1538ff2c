#pragma once
// What distinguishes one 3D detector from another in the emulator: recall curve, box noise, score
// shape, false-positive rate and the raw-score range. Defaults are the `pvrcnn` profile; the
// sources of every number are in the profile table (detector_profile.cpp) and in
// scenarios/detectors/<name>.yaml.

#include <optional>
#include <string>
#include <vector>

namespace slammot::sim {

/// How the latent score logit s (confidence = sigmoid(s)) becomes the detector's own raw score.
enum class RawScoreKind {
  kSigmoid,  ///< raw = sigmoid(raw_score_scale * s + raw_score_offset), in [0, 1] (PV-RCNN, SECOND)
  kLinear,   ///< raw = raw_score_scale * s + raw_score_offset, unbounded (PointRCNN logits)
};

/// Persistent false positives of one class (issue 20; used only when
/// DetectorConfig::persistent_fp_enabled). Defaults: PointRCNN cars, see pointrcnnProfile().
struct PersistentFpClass {
  double birth_rate_per_frame = 0.35;  ///< Poisson mean of new phantoms per frame.
  double min_lifetime_frames = 2.0;    ///< Lifetime = min + Geometric(mean - min) frames, the mean
  double short_mean_lifetime_frames = 2.56;  ///< being the short mode's, or with probability
  double jitter_sigma_m = 0.13;    ///< Per-axis (x, y) Gaussian jitter about the anchor, per frame.
  double score_mean_excess = 1.0;  ///< Phantom level: s = score_floor + Exponential(mean), logit.
  double score_sigma = 0.38;       ///< Per-frame score noise about that level, logit units.
  double long_lifetime_fraction = 0.2;     ///< this fraction the long mode's (walls that fire
  double long_mean_lifetime_frames = 7.7;  ///< for seconds, the tail a single mode misses).
  /// A real ghost flickers: between its first and last report (both kept) a phantom in view is
  /// reported each frame with this probability (the lifetime being the ghost's span).
  double interior_detect_probability = 1.0;
  /// The long mode's own score level mean and flicker: a real ghost that lasts scores higher and
  /// fires more steadily (one latent strength behind all three). Unset: the short mode's values.
  std::optional<double> long_score_mean_excess{};
  std::optional<double> long_interior_detect_probability{};

  double scoreMeanExcess(bool long_mode) const {
    return long_mode ? long_score_mean_excess.value_or(score_mean_excess) : score_mean_excess;
  }
  double interiorDetectProbability(bool long_mode) const {
    return long_mode ? long_interior_detect_probability.value_or(interior_detect_probability)
                     : interior_detect_probability;
  }
};

/// Per-class phantoms and the test that their clutter anchor is in view.
struct PersistentFpParams {
  PersistentFpClass car;
  PersistentFpClass pedestrian{0.19, 2.0, 2.7, 0.05, 0.63, 0.26, 0.08, 10.0};
  PersistentFpClass cyclist{0.07, 2.0, 2.4, 0.07, 0.72, 0.29, 0.2, 5.5};
  double anchor_radius_m = 1.5;  ///< A wall anchor is in view while this close to its return ...
  int anchor_min_points = 3;  ///< ... lie at least this many wall returns (parked: points on it).
  /// What DetectorConfig::persistent_fp_enabled starts at for a config of this profile (a
  /// scenario's `persistent_false_positives: {enabled: ...}` decides over it).
  bool enabled = false;
};

struct DetectorProfile {
  std::string name = "pvrcnn";

  // --- Detection probability: p = recall_max * sigmoid(k (log(n+1) - log(n50+1))) * occ(vf), 0 at
  // n = 0.
  double recall_max = 0.97;  ///< Saturated recall of a fully visible, well-sampled object.
  double points_at_half_recall = 5.0;  ///< n50: points on object where p = recall_max / 2 (vf = 1).
  double recall_slope = 2.5;           ///< k: logistic slope per unit of log(points + 1).
  double occlusion_recall_drop = 0.25;  ///< occ(vf) = 1 - drop (1 - visible_fraction).
  double detection_latent_corr = 0.6;   ///< Frame-to-frame correlation of the point-driven draw.
  double max_range_m = 100.0;           ///< Objects farther (horizontal range) are never detected.
  /// The detector's point-cloud box in the sensor frame, |x| <= half length and |y| <= half width
  /// (a KITTI model's PC_AREA_SCOPE, mirrored behind the sensor): nothing outside it is detected,
  /// false positives included. 0: no box.
  double scope_half_length_m = 0.0;
  double scope_half_width_m = 0.0;

  // --- Centre noise, 1-sigma, in the sensor frame; sigma = base + per_m * range, times occlusion
  // gain.
  double center_sigma_across_m = 0.045;  ///< Across the sensor ray (horizontal).
  double center_sigma_across_per_m = 0.0009;
  double center_sigma_along_m = 0.032;  ///< Along the sensor ray (depth).
  double center_sigma_along_per_m = 0.0034;
  double center_sigma_z_m = 0.045;
  double center_sigma_z_per_m = 0.0008;
  double occlusion_sigma_gain = 1.0;     ///< All sigmas times 1 + gain (1 - visible_fraction).
  double occlusion_bias_fraction = 0.5;  ///< Pull toward the visible points' centroid, at vf = 0.
  double occlusion_bias_below_visible = 0.5;  ///< No pull above this visible fraction.
  double center_error_corr = 0.75;            ///< AR(1) coefficient per frame of the centre error.

  // --- Size and yaw noise, 1-sigma. Size sigmas scale with the object's size over a KITTI car's.
  double length_sigma_m = 0.15;
  double length_sigma_per_m = 0.0025;
  double width_sigma_m = 0.08;
  double height_sigma_m = 0.06;
  double size_error_corr = 0.9;  ///< AR(1) coefficient per frame of the size error.
  double yaw_sigma_rad = 0.012;
  double yaw_sigma_per_m = 0.0006;  ///< rad per metre of range.
  double yaw_error_corr = 0.7;
  double yaw_flip_rate = 0.015;           ///< Stationary fraction of frames with heading off by pi.
  double yaw_flip_mean_run_frames = 2.0;  ///< Mean length of a flip episode.

  // --- Score: s = offset + iou_gain (IoU - iou_ref) + points_gain min(log((n+1)/(n50+1)), sat)
  //     + AR(1) noise; confidence = sigmoid(s).
  double score_offset = 2.2;
  double score_iou_gain = 9.0;  ///< Per unit of 3D IoU of the emitted box with GT.
  double score_iou_ref = 0.8;
  double score_points_gain = 0.5;        ///< Per unit of log point ratio.
  double score_points_saturation = 2.0;  ///< Log point ratio above which evidence adds nothing.
  /// Points the log ratio is taken against; 0: points_at_half_recall (a detector can find a car
  /// long before it is sure of it, so the two may differ).
  double score_points_ref = 0.0;
  double score_noise_sigma = 1.0;  ///< Logit units.
  double score_noise_corr = 0.5;   ///< AR(1) coefficient per frame of the score noise.
  double score_floor = -2.197;     ///< Output threshold of the detector, logit units (TPs clamp).
  RawScoreKind raw_score_kind = RawScoreKind::kSigmoid;
  double raw_score_scale = 1.0;
  double raw_score_offset = 0.0;

  // --- False positives and duplicates.
  double fp_rate_per_frame = 1.5;  ///< Poisson mean of false positives per frame.
  /// Horizontal field of view [deg] fp_rate_per_frame and the phantoms' birth rates are counted
  /// in: a real detector measured in a camera's view fires on clutter all around once it sees
  /// 360 degrees, so the emulator draws rate x 360 / fov per sweep.
  double fp_rate_fov_deg = 360.0;
  double fp_on_clutter_fraction = 0.8;  ///< Share placed on buildings/obstacles/parked rows.
  /// Clutter returns picked with weight r^k (false_positives.hpp ClutterPicker): 2 = per square
  /// metre of clutter seen; also where this class's phantoms are born.
  double fp_clutter_range_exponent = 2.0;
  double fp_score_mean_excess = 0.9;  ///< FP s = score_floor + Exponential(mean), logit units.
  double fp_min_range_m = 3.0;
  double fp_max_range_m = 60.0;
  double duplicate_rate = 0.0;        ///< Per emitted true detection, chance of a second box.
  double duplicate_score_drop = 2.0;  ///< Logit units below the original's score.
  double duplicate_sigma_m = 0.4;     ///< Extra centre offset of the duplicate.

  // --- Persistent false positives (used while DetectorConfig::persistent_fp_enabled).
  PersistentFpParams persistent_fp;
};

/// A numeric profile field by name, for YAML profiles and overrides.
struct DetectorProfileField {
  const char* key;
  double DetectorProfile::*member;
};
const std::vector<DetectorProfileField>& detectorProfileFields();

/// Built-in profiles: "pvrcnn" | "pointrcnn" | "second", and the per-class ones of
/// detectorClassProfileNames(). Throws std::invalid_argument listing them.
DetectorProfile detectorProfileByName(const std::string& name);
/// Whole-detector profiles (cars; every class unless the config sets per-class profiles).
std::vector<std::string> detectorProfileNames();
/// Profiles of one class's detector: "pointrcnn-pedestrian" | "pointrcnn-cyclist" (PointRCNN's
/// KITTI Pedestrian and Cyclist models), for DetectorConfig::pedestrian_profile / cyclist_profile.
std::vector<std::string> detectorClassProfileNames();

/// Latent score logit -> the detector's raw score, and back to the calibrated confidence in [0, 1].
double rawScoreFromLatent(const DetectorProfile& profile, double latent_logit);
double confidenceFromRawScore(const DetectorProfile& profile, double raw_score);
/// The c_det the tracker gets for a raw score: what `slammot kitti`'s automatic score
/// calibration makes of this detector's raw scores (logits, kLinear: the sigmoid of the raw score;
/// probabilities, kSigmoid: the raw score itself). So a simulated run and a replay of the same
/// detector's files feed the tracker the same confidence for the same raw score.
double replayConfidence(const DetectorProfile& profile, double raw_score);

}  // namespace slammot::sim
