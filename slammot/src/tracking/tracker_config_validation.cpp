// validateTrackerConfig: the ranges inside which the tracker's equations are defined. Called where
// a config is built from user input (eval's core settings), so a bad value is named before a run.

#include "slammot/tracking/tracker_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace slammot {
namespace {

template <typename T>
void require(bool ok, const std::string& field, const char* rule, T value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "tracker." << field << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(msg.str());
}

void requirePositive(double v, const std::string& field) {
  require(std::isfinite(v) && v > 0.0, field, "finite and > 0", v);
}

void requireNonNegative(double v, const std::string& field) {
  require(std::isfinite(v) && v >= 0.0, field, "finite and >= 0", v);
}

void requireUnit(double v, const std::string& field) {
  require(v >= 0.0 && v <= 1.0, field, "in [0, 1]", v);  // false for NaN
}

void validateDetectionNoise(const DetectionNoiseConfig& n, const std::string& p) {
  requirePositive(n.sigma_along_ray_m, p + "detection_noise.sigma_along_ray_m");
  requirePositive(n.sigma_across_ray_m, p + "detection_noise.sigma_across_ray_m");
  requirePositive(n.sigma_z_m, p + "detection_noise.sigma_z_m");
  requirePositive(n.sigma_yaw_rad, p + "detection_noise.sigma_yaw_rad");
}

void validateProcessNoise(const CtrvNoiseConfig& n, const std::string& p) {
  requirePositive(n.sigma_xy_m_per_sqrt_s, p + "process_noise.sigma_xy_m_per_sqrt_s");
  requirePositive(n.sigma_z_m_per_sqrt_s, p + "process_noise.sigma_z_m_per_sqrt_s");
  requirePositive(n.sigma_yaw_rad_per_sqrt_s, p + "process_noise.sigma_yaw_rad_per_sqrt_s");
  requirePositive(n.sigma_v_mps_per_sqrt_s, p + "process_noise.sigma_v_mps_per_sqrt_s");
  requirePositive(n.sigma_omega_radps_per_sqrt_s, p + "process_noise.sigma_omega_radps_per_sqrt_s");
}

/// `p` is the model's dotted prefix ("classes.pedestrian.").
void validateClassModel(const ClassModel& m, const std::string& p) {
  validateDetectionNoise(m.detection_noise, p);
  validateProcessNoise(m.process_noise, p);
  requirePositive(m.prediction_gate_max_sigma_m, p + "prediction_gate_max_sigma_m");
  requireNonNegative(m.prediction_gate_accel_along_mps2, p + "prediction_gate_accel_along_mps2");
  requireNonNegative(m.prediction_gate_accel_across_mps2, p + "prediction_gate_accel_across_mps2");
  requireUnit(m.birth_min_confidence, p + "birth_min_confidence");
  require(m.confirm_hits >= 1, p + "confirm_hits", ">= 1", m.confirm_hits);
  requireUnit(m.report_min_mean_confidence, p + "report_min_mean_confidence");
  require(m.tentative_max_missed_frames >= 0, p + "tentative_max_missed_frames", ">= 0",
          m.tentative_max_missed_frames);
  require(m.max_missed_frames >= 0, p + "max_missed_frames", ">= 0", m.max_missed_frames);
  require(m.max_reported_misses >= 0, p + "max_reported_misses", ">= 0", m.max_reported_misses);
  requirePositive(m.birth_max_speed_mps, p + "birth_max_speed_mps");
  requireUnit(m.duplicate_min_bev_iou, p + "duplicate_min_bev_iou");
}

void validateAb3dmot(const Ab3dmotConfig& a) {
  require(a.min_hits >= 1, "ab3dmot.min_hits", ">= 1", a.min_hits);
  require(a.max_age_frames >= 1, "ab3dmot.max_age_frames", ">= 1", a.max_age_frames);
  require(a.iou_threshold >= 0.0 && a.iou_threshold < 1.0, "ab3dmot.iou_threshold", "in [0, 1)",
          a.iou_threshold);
  requirePositive(a.init_pos_variance, "ab3dmot.init_pos_variance");
  requirePositive(a.init_vel_variance, "ab3dmot.init_vel_variance");
  requirePositive(a.process_pos_variance, "ab3dmot.process_pos_variance");
  requirePositive(a.process_vel_variance, "ab3dmot.process_vel_variance");
  requirePositive(a.measurement_variance, "ab3dmot.measurement_variance");
}

}  // namespace

void validateTrackerConfig(const TrackerConfig& c) {
  // Confidences (Eq. 1, 5, 7).
  requireUnit(c.confidence.alpha, "alpha");
  requireNonNegative(c.confidence.beta, "beta");
  requirePositive(c.gate.gate_sigma, "gate_sigma");
  requirePositive(c.confidence.min_covariance_scale, "min_covariance_scale");
  requirePositive(c.confidence.max_covariance_scale, "max_covariance_scale");
  require(c.confidence.min_covariance_scale <= c.confidence.max_covariance_scale,
          "min_covariance_scale", "<= max_covariance_scale", c.confidence.min_covariance_scale);
  // Prediction gate (Eq. 7').
  requirePositive(c.gate.prediction_gate_chi2, "prediction_gate_chi2");
  require(c.gate.prediction_gate_min_c_pre > 0.0 && c.gate.prediction_gate_min_c_pre <= 1.0,
          "prediction_gate_min_c_pre", "in (0, 1]", c.gate.prediction_gate_min_c_pre);
  // Track management.
  requireUnit(c.lifecycle.min_detection_confidence, "min_detection_confidence");
  requireUnit(c.gate.revival_min_confidence, "revival_min_confidence");
  require(c.lifecycle.reacquire_min_misses >= 0, "reacquire_min_misses", ">= 0 (0 = off)",
          c.lifecycle.reacquire_min_misses);
  requirePositive(c.lifecycle.reacquire_max_accel_mps2, "reacquire_max_accel_mps2");
  requireUnit(c.lifecycle.size_smoothing, "size_smoothing");
  require(c.lifecycle.score_drop_per_miss >= 0.0, "score_drop_per_miss", ">= 0",
          c.lifecycle.score_drop_per_miss);
  require(c.lifecycle.output_lag_frames >= 0 && c.lifecycle.output_lag_frames <= 1000,
          "output_lag_frames", "in [0, 1000] (0 = online)", c.lifecycle.output_lag_frames);
  // Fixed-lag window (Eq. 11-13).
  require(c.window.window_frames >= 2, "window_frames", ">= 2", c.window.window_frames);
  require(c.window.solver_max_iterations >= 1, "solver_max_iterations", ">= 1",
          c.window.solver_max_iterations);
  require(c.window.max_association_rounds >= 1, "max_association_rounds", ">= 1",
          c.window.max_association_rounds);
  require(c.window.flood_warning_detections >= 1, "flood_warning_detections", ">= 1",
          c.window.flood_warning_detections);
  requirePositive(c.unknown_ego.sigma_xy_m_per_sqrt_s, "unknown_ego_sigma_xy_m_per_sqrt_s");
  requirePositive(c.unknown_ego.gate_max_sigma_m, "unknown_ego_gate_max_sigma_m");
  requireNonNegative(c.unknown_ego.gate_accel_across_mps2, "unknown_ego_gate_accel_across_mps2");
  validateAb3dmot(c.ab3dmot);
  validateClassModel(c.classes.car, "classes.car.");
  validateClassModel(c.classes.pedestrian, "classes.pedestrian.");
  validateClassModel(c.classes.cyclist, "classes.cyclist.");
}

}  // namespace slammot
