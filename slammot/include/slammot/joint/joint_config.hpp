#pragma once
// Configuration of the joint ego-object factor graph (paper Sec. III-E, Eq. 8-13; docs/method.md).
// The object half (window length, noise, association) is the tracker's TrackerConfig; this struct
// holds what the joint graph adds on top: the ego keyframe window, the prior, and the solve guard.

namespace slammot {

struct JointConfig {
  // --- ego keyframe window (fixed lag) ---
  /// Ego keyframes kept as states; the oldest is held constant (older states are fixed) unless
  /// marginalize_ego_keyframes. Raised to the tracker's window_frames so every window frame has its
  /// keyframe.
  int window_keyframes = 8;
  /// A keyframe leaving the window is marginalised (marginal_prior_factor.hpp): its factors become
  /// a Gaussian prior on the new oldest keyframe, which is then a state, not held constant.
  bool marginalize_ego_keyframes = false;

  /// Object tracks slower than this (m/s) do not inform the ego: their perception factors see
  /// constant copies of the ego poses (EgoDecoupling, object_window.hpp). 0: every track does.
  double decouple_ego_below_speed_mps = 1.0;
  /// Nor do tracks with fewer associated detections than this (Track::hits): until its held
  /// window anchor has left the two-point initialisation (window_frames + 1 hits), the anchor's
  /// velocity is one chord of two noisy boxes, held exact, and pulls the ego. 0: no such rule.
  int couple_ego_min_track_hits = 6;
  /// Nor do tracks whose aspect (the direction the sensor sees them from, in their own frame)
  /// turned by more than this (rad) between an older window state with a detection and the newest
  /// (ego_trust.hpp): the detector's centre error follows the faces it sees, so a turning aspect
  /// reads as motion and would pull the ego. 0: no such rule.
  double decouple_ego_above_aspect_change_rad = 0.2;

  // --- gauge prior on the first keyframe (Eq. 13, e_p) ---
  double prior_sigma_translation_m = 1e-3;
  double prior_sigma_rotation_rad = 1e-4;

  // --- odometry factor (Eq. 9) ---
  /// Floors added to the odometry covariance of each keyframe step, per axis of the keyframe
  /// frame (x forward, y left, z up), so an over-confident (or zero) covariance never makes the
  /// graph stiff or singular; the odometry's own covariance (ICP Hessian plus
  /// odometry.covariance_floor_* per scan) comes on top. Vertical and pitch are set from the
  /// odometry's measured error between consecutive keyframes on the bench suite (docs/method.md,
  /// "Odometry factor noise"): the ground plane pins them far better than the horizontal axes.
  double min_odometry_sigma_forward_m = 2e-3;
  double min_odometry_sigma_lateral_m = 2e-3;
  double min_odometry_sigma_vertical_m = 6e-4;
  double min_odometry_sigma_roll_rad = 2e-4;
  double min_odometry_sigma_pitch_rad = 5e-5;
  double min_odometry_sigma_yaw_rad = 2e-4;
  /// Ceilings on the floored covariance's per-axis sigma of a keyframe step (0: none): where a
  /// scan barely registers, its honest covariance would let the object factors, false tracks
  /// around the ego included, place the keyframe alone; capped, they can only nudge it.
  double max_odometry_sigma_translation_m = 5e-3;
  double max_odometry_sigma_rotation_rad = 5e-4;
  /// Covariance used when the odometry gives no usable one (non-finite, not SPD).
  double fallback_odometry_sigma_translation_m = 0.5;
  double fallback_odometry_sigma_rotation_rad = 0.05;

  // --- solver ---
  int solver_max_iterations = 10;  ///< Per association round.
  /// A solve is rejected (state kept as predicted) when it moves the current keyframe farther
  /// than this from where the odometry put it, ...
  double max_ego_correction_m = 2.0;
  double max_ego_correction_rad = 0.2;
  /// ... or when its final cost exceeds the initial one by this factor.
  double max_cost_increase_ratio = 1.0 + 1e-6;

  // --- consistency check ---
  /// Every this many keyframes the solver's covariance of the newest keyframe is reported
  /// (JointStepResult::ego_covariance, for the NEES in results.json). 0: never.
  int covariance_every_n_keyframes = 10;
  /// The reported covariance adds the held anchor's own uncertainty, carried from keyframe to
  /// keyframe (EgoKeyframeWindow::marginalCovariance); false: conditional on the anchor, i.e. only
  /// the window's information (over-confident: the anchor is not known exactly).
  bool propagate_anchor_covariance = true;
  /// The reported covariance's model (not the solve's weights; ego_covariance_model.hpp). The
  /// map's error, carried from keyframe to keyframe, grows per keyframe step by drift^2 *
  /// distance (m) on its axis plus the odometry's calibrated step covariance
  /// (OdometryConfig::calibrated_*); each keyframe adds, not carried, covariance_scan_scale * its
  /// scan's s^2 H^-1 and turn^2 * |rotation of its step| (rad) on the horizontal translation and
  /// yaw. Fitted on six bench scenarios (eval/BENCHMARKS.md, "Ego NEES, session 12").
  double covariance_scan_scale = 22.6;
  double covariance_drift_horizontal_m = 5.0e-4;  ///< Forward and lateral, per sqrt(m).
  double covariance_drift_vertical_m = 4.2e-4;    ///< Per sqrt(m).
  double covariance_drift_tilt_rad = 2.3e-5;      ///< Roll and pitch, per sqrt(m).
  double covariance_drift_yaw_rad = 1.7e-5;       ///< Per sqrt(m).
  double covariance_turn_translation_m = 0.155;   ///< Per sqrt(rad) of the keyframe step.
  double covariance_turn_yaw_rad = 0.0086;        ///< Per sqrt(rad) of the keyframe step.
  /// The object factors' whitened residual variance in the joint graph's sandwich covariance
  /// (their weights are at least Gamma, wider than the detections' real noise): < 1 counts them
  /// as that much more informative than their weights say.
  double covariance_object_noise_scale = 0.01;

  // --- offline full-batch smoothing ---
  /// Keep every keyframe, odometry factor, object state and association for smoothedTrajectory().
  /// Memory then grows with the sequence; the online per-frame cost does not.
  bool keep_history_for_batch = false;
  int batch_max_iterations = 30;
};

/// Throws std::invalid_argument naming the first unusable field.
void validateJointConfig(const JointConfig& config);

}  // namespace slammot
