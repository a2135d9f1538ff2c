#include "sim/detector/detector_model.hpp"

#include <algorithm>
#include <cmath>

namespace slammot::sim {
namespace {

// KITTI mean car size (l, w, h) in metres, the reference the size sigmas are quoted for.
constexpr double kRefLength = 3.88;
constexpr double kRefWidth = 1.63;
constexpr double kRefHeight = 1.53;

double occlusionGain(const DetectorProfile& p, double visible_fraction) {
  return 1.0 + p.occlusion_sigma_gain * (1.0 - std::clamp(visible_fraction, 0.0, 1.0));
}

double sizeScale(double size_m, double ref_m) { return std::clamp(size_m / ref_m, 0.2, 3.0); }

}  // namespace

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

bool inScope(const DetectorProfile& p, const Eigen::Vector3d& c) {
  return (p.scope_half_length_m <= 0.0 || std::abs(c.x()) <= p.scope_half_length_m) &&
         (p.scope_half_width_m <= 0.0 || std::abs(c.y()) <= p.scope_half_width_m);
}

double standardNormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double detectionProbability(const DetectorProfile& p, int points_on_object, double visible_fraction,
                            double range_m) {
  if (points_on_object <= 0 || range_m > p.max_range_m) return 0.0;
  const double x = std::log(points_on_object + 1.0) - std::log(p.points_at_half_recall + 1.0);
  const double occ = 1.0 - p.occlusion_recall_drop * (1.0 - std::clamp(visible_fraction, 0.0, 1.0));
  return std::clamp(p.recall_max * logistic(p.recall_slope * x) * occ, 0.0, 1.0);
}

CenterSigmas centerSigmas(const DetectorProfile& p, double range_m, double visible_fraction) {
  const double g = occlusionGain(p, visible_fraction);
  CenterSigmas s;
  s.along_m = g * (p.center_sigma_along_m + p.center_sigma_along_per_m * range_m);
  s.across_m = g * (p.center_sigma_across_m + p.center_sigma_across_per_m * range_m);
  s.z_m = g * (p.center_sigma_z_m + p.center_sigma_z_per_m * range_m);
  return s;
}

SizeSigmas sizeSigmas(const DetectorProfile& p, double range_m, double visible_fraction,
                      double length_m, double width_m, double height_m) {
  const double g = occlusionGain(p, visible_fraction);
  SizeSigmas s;
  s.length_m =
      g * sizeScale(length_m, kRefLength) * (p.length_sigma_m + p.length_sigma_per_m * range_m);
  s.width_m = g * sizeScale(width_m, kRefWidth) * p.width_sigma_m;
  s.height_m = g * sizeScale(height_m, kRefHeight) * p.height_sigma_m;
  return s;
}

double yawSigma(const DetectorProfile& p, double range_m, double visible_fraction) {
  return occlusionGain(p, visible_fraction) * (p.yaw_sigma_rad + p.yaw_sigma_per_m * range_m);
}

double latentScoreMean(const DetectorProfile& p, double iou_with_gt, int points_on_object) {
  const double ref = p.score_points_ref > 0.0 ? p.score_points_ref : p.points_at_half_recall;
  const double log_ratio =
      std::min(std::log(std::max(points_on_object, 0) + 1.0) - std::log(ref + 1.0),
               p.score_points_saturation);
  return p.score_offset + p.score_iou_gain * (iou_with_gt - p.score_iou_ref) +
         p.score_points_gain * log_ratio;
}

OnOffMarkov onOffMarkov(double off_rate, double mean_off_run_frames) {
  OnOffMarkov m;
  const double rate = std::clamp(off_rate, 0.0, 0.999);
  m.p_off_to_on = 1.0 / std::max(mean_off_run_frames, 1.0);
  m.p_on_to_off = std::min(1.0, rate * m.p_off_to_on / (1.0 - rate));
  return m;
}

}  // namespace slammot::sim
