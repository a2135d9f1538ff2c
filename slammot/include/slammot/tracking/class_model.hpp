#pragma once
// The per-class part of the tracker's configuration (TrackerConfig::classes): detector noise,
// CTRV process noise, gate caps and track life cycle of a car, a pedestrian and a cyclist.

namespace slammot {

/// Gamma: the detector's base covariance, expressed along/across the sensor ray of each detection
/// (box centre noise is larger along the ray; see docs/simulation.md, "Detector emulator").
struct DetectionNoiseConfig {
  double sigma_along_ray_m = 0.30;
  double sigma_across_ray_m = 0.20;
  double sigma_z_m = 0.20;
  double sigma_yaw_rad = 0.20;
};

/// Process noise of the CTRV model as random walks: variances grow linearly with the step dt.
struct CtrvNoiseConfig {
  double sigma_xy_m_per_sqrt_s = 0.5;  ///< Position model error (lateral slip, mismatch).
  double sigma_z_m_per_sqrt_s = 0.2;
  double sigma_yaw_rad_per_sqrt_s = 0.15;
  /// Speed random walk (longitudinal acceleration). SUMO cars brake at up to 4.5 m/s^2 for a red
  /// light; a smaller one left the window lagging behind a braking car and its prediction ahead
  /// of it (figures: eval/BENCHMARKS.md, "Figures moved from core comments").
  double sigma_v_mps_per_sqrt_s = 4.0;
  /// Turn-rate random walk. A car entering a roundabout goes from 0 to ~0.8 rad/s within ~1 s;
  /// a smaller one made the fixed-lag window too stiff to follow that (track lost in the curve;
  /// tests/tracking/curved_motion_test.cpp, figures in eval/BENCHMARKS.md).
  double sigma_omega_radps_per_sqrt_s = 1.0;
};

/// What differs between a car, a pedestrian and a cyclist: the detector's noise, the motion
/// model's process noise, the gate's caps and the track life cycle. Every class has one; the
/// defaults (defaultClassModels) say where each class's values come from.
struct ClassModel {
  DetectionNoiseConfig detection_noise;
  CtrvNoiseConfig process_noise;
  /// Cap of the track's horizontal sigma in the gate [m] at tau = 0; while the track coasts the
  /// cap grows by a_sigma tau^2 / 2, the position error of an acceleration of one sigma a_sigma
  /// over the coast (braking, pulling away, curving), along and across the heading: a fixed cap
  /// lost the cars that braked or pulled away during a long gap.
  double prediction_gate_max_sigma_m = 0.5;
  double prediction_gate_accel_along_mps2 = 1.0;   ///< a_sigma along the heading [m/s^2].
  double prediction_gate_accel_across_mps2 = 0.5;  ///< a_sigma across the heading [m/s^2].
  double birth_min_confidence = 0.5;  ///< Unmatched detections at or above start a track.
  int confirm_hits = 3;               ///< Hits before a track is reported.
  /// A confirmed track is reported only while the mean c_det of its hits is at least this: a
  /// real detector's false positives repeat in place for several frames, with lower scores than
  /// true objects. The track lives on unreported, so a true object whose first detections were
  /// weak keeps its identity when they grow stronger.
  double report_min_mean_confidence = 0.0;
  int tentative_max_missed_frames = 0;  ///< An unconfirmed track dies after more misses than this.
  int max_missed_frames = 12;           ///< N: a confirmed track dies after more misses than this.
  /// A confirmed track is reported (as a box in the output) while it has at most this many
  /// consecutive misses. It keeps predicting, and can be re-associated with its identity, for
  /// up to max_missed_frames; only the reporting stops (reporting the whole coast made every
  /// ended track N false positives). AB3DMOT reports up to max_age - 1 = 1 predicted frame.
  int max_reported_misses = 2;
  double birth_max_speed_mps = 40.0;  ///< Two-point initialisation: gate of the second hit.
  /// Two confirmed tracks of the class whose BEV boxes overlap at least this much follow one
  /// object and are merged (duplicate_tracks.hpp); 0 = off (cars, and fg3dmot and ab3dmot as
  /// published).
  double duplicate_min_bev_iou = 0.5;
  /// The velocity block read as a holonomic constant velocity (vx, vy; ctrv.hpp cvPropagate)
  /// instead of CTRV's (v along the heading, omega): motion free of the box heading.
  bool constant_velocity_motion = false;
};

struct ClassModels {
  ClassModel car;
  ClassModel pedestrian;
  ClassModel cyclist;
};

/// The documented per-class defaults (tracker_config.cpp says where each value comes from).
ClassModels defaultClassModels();

}  // namespace slammot
