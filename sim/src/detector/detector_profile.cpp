#include "sim/detector/detector_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "class_profiles.hpp"

namespace slammot::sim {
namespace {

// Sources (M = measured by matching AB3DMOT's PointRCNN KITTI val detections to label_02 at 3D
// IoU >= 0.5, 11 val sequences, 3908 frames, 9550 GT cars; the method is in
// scenarios/detectors/pointrcnn.yaml):
//  M: recall 0.91; FP 2.77/frame above PointRCNN's output floor; raw scores: TP median 8.86, FP
//     median 0.42, FP - floor ~ Exponential(mean 1.83), floor -0.85, max 15.7; Spearman(score,
//     IoU) over TPs 0.63; pi flips 1.8 %; centre sigma along the ray 0.077/0.115/0.183/0.278 m and
//     across 0.062/0.078/0.092/0.114 m at 0-15/15-30/30-45/45-90 m; lag-1 autocorrelation of the
//     centre error 0.71 (along) / 0.58 (across); unoccluded cars < 40 m missed 2.1 % of frames.
//  AB3DMOT get_threshold(): PointRCNN KITTI Car operating point 3.240738 (raw) -> confidence 0.5.
//  OpenPCDet kitti_models/{pv_rcnn,second}.yaml: POST_PROCESSING.SCORE_THRESH 0.1 -> floor.
//  KITTI car 3D AP (moderate, test): PV-RCNN 81.43, PointRCNN 75.76, SECOND 73.66, which orders
//  recall and noise of the two profiles without measured data (their scaling is an assumption).
//  simulation-stack.md 4.2: n50 ~ 5-10 points, saturation above ~50-100 points.

DetectorProfile pvrcnnProfile() { return DetectorProfile{}; }

DetectorProfile pointrcnnProfile() {
  DetectorProfile p;
  p.name = "pointrcnn";
  // Recall, sigmas and correlations: F = fitted to the `slammot fidelity` rows of PointRCNN on
  // the train-minus-val sequences (eval/kitti/seqmap.train-minus-val; eval/BENCHMARKS.md).
  p.recall_max = 1.0;             // F: recall of near cars, with the config's random_miss_rate
  p.points_at_half_recall = 3.0;  // F: recall of occluded cars (the fewest points)
  // PointRCNN's KITTI models see the points 0-70.4 m ahead and 40 m to either side
  // (PC_AREA_SCOPE; its boxes end there), mirrored behind the sensor for the 360-degree sweep.
  p.scope_half_length_m = 70.4;
  p.scope_half_width_m = 40.0;
  p.fp_max_range_m = 70.0;        // F: false positives' range
  p.occlusion_recall_drop = 0.0;  // the points occlusion removes carry the drop (no second one)
  // The sigmas are fitted over all cars, occluded ones included: no second occlusion factor, and
  // no extra pull toward the visible faces either.
  p.occlusion_sigma_gain = 0.0;
  p.occlusion_bias_fraction = 0.0;
  p.center_sigma_across_m = 0.021;  // F: least squares over the four range bins
  p.center_sigma_across_per_m = 0.0016;
  p.center_sigma_along_m = 0.041;  // F: same fit
  p.center_sigma_along_per_m = 0.0026;
  p.center_sigma_z_m = 0.055;  // M: 0.064 .. 0.113 m
  p.center_sigma_z_per_m = 0.001;
  p.length_sigma_m = 0.228;  // F: no range trend fitted (one marginal row)
  p.length_sigma_per_m = 0.0;
  p.width_sigma_m = 0.070;   // F
  p.height_sigma_m = 0.071;  // F
  p.yaw_sigma_rad = 0.024;   // F: flips folded
  p.yaw_sigma_per_m = 0.0;
  p.yaw_flip_rate = 0.033;     // F
  p.yaw_error_corr = 0.17;     // F: lag-1 autocorrelation of the small yaw error
  p.center_error_corr = 0.65;  // F: one coefficient between the along- and across-ray lag-1
  p.score_offset = 2.3;        // F, with the gains and noise: TP raw score quantiles
  p.score_iou_gain = 12.0;     // and Spearman(score, IoU)
  p.score_noise_sigma = 1.1;
  p.score_points_gain = 0.7;  // F: cars with fewer points than a confident detection's
  p.score_points_ref = 30.0;  // score low (the TP score p05)
  p.score_points_saturation = 1.0;
  p.score_floor = -2.045;  // M: raw floor -0.85 = 2 s + 3.24
  p.raw_score_kind = RawScoreKind::kLinear;
  p.raw_score_scale = 2.0;        // M: spreads TPs to the measured 2.4 .. 13.3 (5-95 %)
  p.raw_score_offset = 3.240738;  // AB3DMOT operating point
  // False positives in the camera's view, drawn over the sweep at x 360 / 80 (the phantoms' birth
  // rates below too, measured in the same view). PointRCNN's false positives recur on the same
  // clutter, flickering, so the profile has the persistent phantoms on, and the i.i.d. rate is the
  // single-box ghosts only (docs/detector-false-positives.md): with the phantoms off, set 2.54 (F:
  // every false positive in view) to keep the total.
  p.fp_rate_per_frame = 1.007;
  p.fp_rate_fov_deg = 80.0;
  // F: the range quantiles once phantoms live as long as real ghosts (2: p50 38.5 m on the
  // roundabout and dense-grid, real 45.8 m)
  p.fp_clutter_range_exponent = 2.25;
  p.persistent_fp.enabled = true;
  // M: the single-box ghosts' 1.244 raw / scale 2 (train-minus-val): they score lower than the
  // ghosts of several boxes the phantoms carry (1.825 raw).
  p.fp_score_mean_excess = 0.622;
  // Persistent false positives from `scripts/kitti-detector-stats`' ghost tracks (world frame,
  // joined over up to two missed frames). M: jitter = "from median step", score = their mean
  // excess and sd within, raw / scale 2. F: lifetimes and flicker, above the "ghost span fit" and
  // "hit rate inside the span" they start from, since a measured span already ends where the
  // ghost left view and the emulator cuts it there again, and a phantom's frames below the score
  // floor are gaps too (fidelity rows "FP ghost span", "FP ghost hit rate"); the car births below
  // the measured 0.37 ghosts of >= 2 boxes per frame, as more land in view than the sweep's share
  // (row "FP ghosts of >= 2 boxes born per frame"). Cars: train-minus-val seqmap; pedestrians and
  // cyclists: all 21 training sequences, since their chains differ between train-minus-val and val
  // beyond the sampling error (docs/fidelity.md, "Fit sets"). Cars: each lifetime mode with its
  // own score level and flicker, M from the ghosts the fit's long mode explains ("ghost long
  // mode" rows of the stats; F: the long flicker above its .781 and the long mean 26, through the
  // rows "FP ghosts of >= 15 boxes" and "FP ghost links over a missed frame").
  p.persistent_fp.car = {0.26, 2.0, 4.6, 0.127, 0.861, 0.3965, 0.193, 26.0, 0.52, 1.3835, 0.85};
  p.persistent_fp.pedestrian = {0.24, 2.0, 5.5, 0.047, 0.633, 0.284, 0.214, 24.0, 0.76};
  p.persistent_fp.cyclist = {0.121, 2.0, 4.6, 0.073, 0.7385, 0.338, 0.282, 16.0, 0.72};
  return p;
}

DetectorProfile secondProfile() {
  DetectorProfile p;
  p.name = "second";
  p.recall_max = 0.93;
  p.points_at_half_recall = 10.0;
  p.center_sigma_across_m = 0.06;  // PointRCNN measurement x 1.1 (assumption)
  p.center_sigma_across_per_m = 0.0012;
  p.center_sigma_along_m = 0.045;
  p.center_sigma_along_per_m = 0.0046;
  p.center_sigma_z_m = 0.06;
  p.center_sigma_z_per_m = 0.0011;
  p.length_sigma_m = 0.21;
  p.length_sigma_per_m = 0.0033;
  p.width_sigma_m = 0.11;
  p.height_sigma_m = 0.08;
  p.yaw_sigma_rad = 0.017;
  p.yaw_sigma_per_m = 0.0008;
  p.yaw_flip_rate = 0.03;  // single-stage, coarser direction classifier (assumption)
  p.score_offset = 1.8;
  p.score_iou_gain = 5.5;     // classification-only score: flatter quality relation than
  p.score_noise_sigma = 1.1;  // the IoU-guided heads of PV-RCNN / PointRCNN (assumption)
  p.raw_score_scale = 0.8;
  p.raw_score_offset = -0.2;
  p.score_floor = -2.496;  // sigmoid(0.8 s - 0.2) = 0.1 (OpenPCDet SCORE_THRESH)
  p.fp_rate_per_frame = 2.5;
  p.fp_score_mean_excess = 1.1;
  return p;
}

}  // namespace

const std::vector<DetectorProfileField>& detectorProfileFields() {
  using P = DetectorProfile;
  static const std::vector<DetectorProfileField> fields = {
      {"recall_max", &P::recall_max},
      {"points_at_half_recall", &P::points_at_half_recall},
      {"recall_slope", &P::recall_slope},
      {"occlusion_recall_drop", &P::occlusion_recall_drop},
      {"detection_latent_corr", &P::detection_latent_corr},
      {"max_range_m", &P::max_range_m},
      {"scope_half_length_m", &P::scope_half_length_m},
      {"scope_half_width_m", &P::scope_half_width_m},
      {"center_sigma_across_m", &P::center_sigma_across_m},
      {"center_sigma_across_per_m", &P::center_sigma_across_per_m},
      {"center_sigma_along_m", &P::center_sigma_along_m},
      {"center_sigma_along_per_m", &P::center_sigma_along_per_m},
      {"center_sigma_z_m", &P::center_sigma_z_m},
      {"center_sigma_z_per_m", &P::center_sigma_z_per_m},
      {"occlusion_sigma_gain", &P::occlusion_sigma_gain},
      {"occlusion_bias_fraction", &P::occlusion_bias_fraction},
      {"occlusion_bias_below_visible", &P::occlusion_bias_below_visible},
      {"center_error_corr", &P::center_error_corr},
      {"length_sigma_m", &P::length_sigma_m},
      {"length_sigma_per_m", &P::length_sigma_per_m},
      {"width_sigma_m", &P::width_sigma_m},
      {"height_sigma_m", &P::height_sigma_m},
      {"size_error_corr", &P::size_error_corr},
      {"yaw_sigma_rad", &P::yaw_sigma_rad},
      {"yaw_sigma_per_m", &P::yaw_sigma_per_m},
      {"yaw_error_corr", &P::yaw_error_corr},
      {"yaw_flip_rate", &P::yaw_flip_rate},
      {"yaw_flip_mean_run_frames", &P::yaw_flip_mean_run_frames},
      {"score_offset", &P::score_offset},
      {"score_iou_gain", &P::score_iou_gain},
      {"score_iou_ref", &P::score_iou_ref},
      {"score_points_gain", &P::score_points_gain},
      {"score_points_saturation", &P::score_points_saturation},
      {"score_points_ref", &P::score_points_ref},
      {"score_noise_sigma", &P::score_noise_sigma},
      {"score_noise_corr", &P::score_noise_corr},
      {"score_floor", &P::score_floor},
      {"raw_score_scale", &P::raw_score_scale},
      {"raw_score_offset", &P::raw_score_offset},
      {"fp_rate_per_frame", &P::fp_rate_per_frame},
      {"fp_rate_fov_deg", &P::fp_rate_fov_deg},
      {"fp_on_clutter_fraction", &P::fp_on_clutter_fraction},
      {"fp_clutter_range_exponent", &P::fp_clutter_range_exponent},
      {"fp_score_mean_excess", &P::fp_score_mean_excess},
      {"fp_min_range_m", &P::fp_min_range_m},
      {"fp_max_range_m", &P::fp_max_range_m},
      {"duplicate_rate", &P::duplicate_rate},
      {"duplicate_score_drop", &P::duplicate_score_drop},
      {"duplicate_sigma_m", &P::duplicate_sigma_m},
  };
  return fields;
}

std::vector<std::string> detectorProfileNames() { return {"pvrcnn", "pointrcnn", "second"}; }

std::vector<std::string> detectorClassProfileNames() {
  return {"pointrcnn-pedestrian", "pointrcnn-cyclist"};
}

DetectorProfile detectorProfileByName(const std::string& name) {
  if (name == "pvrcnn") return pvrcnnProfile();
  if (name == "pointrcnn") return pointrcnnProfile();
  if (name == "second") return secondProfile();
  if (name == "pointrcnn-pedestrian") return detail::pointrcnnPedestrianProfile();
  if (name == "pointrcnn-cyclist") return detail::pointrcnnCyclistProfile();
  std::string valid;
  for (const auto& n : detectorProfileNames()) valid += (valid.empty() ? "" : ", ") + n;
  for (const auto& n : detectorClassProfileNames()) valid += ", " + n;
  throw std::invalid_argument("unknown detector profile '" + name + "' (valid: " + valid + ")");
}

double rawScoreFromLatent(const DetectorProfile& p, double latent_logit) {
  const double linear = p.raw_score_scale * latent_logit + p.raw_score_offset;
  return p.raw_score_kind == RawScoreKind::kSigmoid ? 1.0 / (1.0 + std::exp(-linear)) : linear;
}

double replayConfidence(const DetectorProfile& p, double raw_score) {
  if (p.raw_score_kind == RawScoreKind::kSigmoid) return std::clamp(raw_score, 0.0, 1.0);
  return 1.0 / (1.0 + std::exp(-raw_score));
}

double confidenceFromRawScore(const DetectorProfile& p, double raw_score) {
  double linear = raw_score;
  if (p.raw_score_kind == RawScoreKind::kSigmoid) {
    const double r = std::clamp(raw_score, 1e-12, 1.0 - 1e-12);
    linear = std::log(r / (1.0 - r));
  }
  const double s = (linear - p.raw_score_offset) / p.raw_score_scale;
  return 1.0 / (1.0 + std::exp(-s));
}

}  // namespace slammot::sim
