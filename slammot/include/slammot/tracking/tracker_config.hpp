#pragma once
// Configuration of the tracker (Sec. III-C..III-E) and of the baselines built from its parts.
// Every field carries its unit; trackerConfigFor() gives each method's documented defaults.

#include <optional>
#include <string_view>

#include "slammot/core/object_class.hpp"

namespace slammot {

/// The tracking methods compared in every table (docs/method.md, "The methods compared").
enum class TrackerMethod {
  kConf,      ///< Full method: prediction confidence + detection covariance from c_det.
  kConfPred,  ///< Prediction confidence only, Sigma_j = Gamma (the paper's Conf SLAMMOT#).
  kFg3dmot,   ///< Max-mixture factor graph without any confidence (Poschmann et al. 2020).
  kAb3dmot,   ///< CV Kalman + Hungarian on 3D IoU (Weng et al. 2020).
};

/// "conf", "conf-pred", "fg3dmot", "ab3dmot"; nullopt for anything else.
std::optional<TrackerMethod> parseTrackerMethod(std::string_view name);
std::string_view toString(TrackerMethod method);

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
  double sigma_xy_m_per_sqrt_s = 0.5;      ///< Position model error (lateral slip, mismatch).
  double sigma_z_m_per_sqrt_s = 0.2;
  double sigma_yaw_rad_per_sqrt_s = 0.15;
  /// Speed random walk (longitudinal acceleration). SUMO cars brake at up to 4.5 m/s^2 for a red
  /// light; 1.5 made the window lag 3 m/s behind a braking van, and its 12-frame prediction 8 m
  /// ahead (intersection-occlusion, GT ego: ID recovery at k = 12 0.93 -> 0.95, roundabout MOTA
  /// 0.924 -> 0.937, IDSW 13 -> 8).
  double sigma_v_mps_per_sqrt_s = 4.0;
  /// Turn-rate random walk. A car entering a roundabout goes from 0 to ~0.8 rad/s within ~1 s;
  /// 0.3 made the fixed-lag window too stiff to follow that (track lost in the curve, roundabout
  /// MOTA 0.27 vs 0.79 for ab3dmot; tests/tracking/curved_motion_test.cpp).
  double sigma_omega_radps_per_sqrt_s = 1.0;
};

/// AB3DMOT's parameters (Weng et al., IROS 2020, Sec. IV: IoU_min = 0.01, Age_max = 2, F_min = 3;
/// github.com/xinshuoweng/AB3DMOT configs/KITTI.yml max_age 2, min_hits 3; Kalman P, Q, R as in
/// AB3DMOT_libs/kalman_filter.py).
struct Ab3dmotConfig {
  int min_hits = 3;              ///< Hits before a track is reported (all tracks in the first frames).
  int max_age_frames = 2;        ///< A track is deleted after this many frames without update.
  double iou_threshold = 0.01;   ///< Minimum 3D IoU of an accepted Hungarian pair.
  double init_pos_variance = 10.0;      ///< P of (x,y,z,yaw,l,w,h).
  double init_vel_variance = 10000.0;   ///< P of (vx,vy,vz), per frame^2.
  double process_pos_variance = 1.0;    ///< Q of (x,y,z,yaw,l,w,h).
  double process_vel_variance = 0.01;   ///< Q of (vx,vy,vz).
  double measurement_variance = 1.0;    ///< R, all seven measured components.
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
  double birth_min_confidence = 0.5;      ///< Unmatched detections at or above start a track.
  int confirm_hits = 3;                   ///< Hits before a track is reported.
  /// A confirmed track is reported only while the mean c_det of its hits is at least this: a
  /// real detector's false positives repeat in place for several frames, with lower scores than
  /// true objects. The track lives on unreported, so a true object whose first detections were
  /// weak keeps its identity when they grow stronger.
  double report_min_mean_confidence = 0.0;
  int tentative_max_missed_frames = 0;    ///< An unconfirmed track dies after more misses than this.
  int max_missed_frames = 12;             ///< N: a confirmed track dies after more misses than this.
  /// A confirmed track is reported (as a box in the output) while it has at most this many
  /// consecutive misses. It keeps predicting, and can be re-associated with its identity, for
  /// up to max_missed_frames; only the reporting stops (reporting the whole coast made every
  /// ended track N false positives). AB3DMOT reports up to max_age - 1 = 1 predicted frame.
  int max_reported_misses = 2;
  double birth_max_speed_mps = 40.0;      ///< Two-point initialisation: gate of the second hit.
  /// Two confirmed tracks of the class whose BEV boxes overlap at least this much follow one
  /// object and are merged (duplicate_tracks.hpp); 0 = off (cars, and fg3dmot and ab3dmot as
  /// published).
  double duplicate_min_bev_iou = 0.5;
};

struct ClassModels {
  ClassModel car;
  ClassModel pedestrian;
  ClassModel cyclist;
};

/// The documented per-class defaults (tracker_config.cpp says where each value comes from).
ClassModels defaultClassModels();

struct TrackerConfig {
  TrackerMethod method = TrackerMethod::kConf;

  // Confidence (Eq. 1, 5, 7; docs/method.md).
  double alpha = 0.03;                  ///< Prediction-confidence filter rate.
  double beta = 80.0;                   ///< Sigma_j = Gamma (1 - c_det) beta.
  double gate_sigma = 6.5;              ///< Association when c_pre ||.||^2 < gate_sigma (Eq. 7).
  double min_covariance_scale = 1.0;    ///< Clamp of (1 - c_det) beta: Sigma never below Gamma.
  double max_covariance_scale = 80.0;   ///< Clamp from above (c_det = 0).
  bool use_prediction_confidence = true;   ///< c_pre scales the gate (false: c_pre := 1 in Eq. 7).
  bool use_detection_covariance = true;    ///< Sigma_j from c_det (false: Sigma_j = Gamma).
  bool weight_by_detection_confidence = true;  ///< Mixture weight w_j = c_det (false: w_j = 1).
  /// Gate on the track's covariance (prediction_gate.hpp, Eq. 7') at the predicted state instead
  /// of Eq. 7's c_pre ||Sigma_j^-1/2 e||^2 < gate_sigma at the solution. On the simulated scenarios
  /// (GT ego) this cut conf's ID switches (roundabout 67 -> 15, dense-grid 49 -> 7) and raised MOTA.
  bool gate_with_prediction_covariance = true;
  double prediction_gate_chi2 = 18.47;        ///< chi^2 of 4 dof at 99.9 % (detector bias is heavy-tailed).
  double prediction_gate_min_c_pre = 0.5;     ///< c_pre floor in Eq. 7': a ghost's decaying c_pre
                                              ///< must not widen the gate without bound.

  // Track management (Sec. III-D, last paragraph).
  double min_detection_confidence = 0.1;  ///< Detections below are discarded before anything else.
  /// A track that takes a detection after at least this many consecutive misses is re-seated:
  /// its window's nodes are all predictions then, the fixed-lag anchor among them, so the solve
  /// cannot move the state to where the object went (a car braking for a red light during a
  /// 12-frame gap ends 3-4 m behind the prediction; held, its box missed the object and a new
  /// track took over). The current state becomes the Kalman fusion of the prediction and the
  /// detection, the speed and turn rate those of the chord from the last update, and the window
  /// restarts from it. 0 disables.
  int reacquire_min_misses = 4;
  /// The re-seated speed differs from the speed at the last update by at most this times the
  /// coast [m/s^2] (0.6 g, a hard stop): a track that re-acquires the next car of a parked row 5 m
  /// on after half a second must not leave at 20 m/s and hop along the row (parked-street, GT ego:
  /// conf MOTA/IDSW .853/24 unbounded, .858/15 at 6, .861/13 at 4.5; KITTI val best MOTA .8699
  /// unbounded, .8710 at 6, .8653 at 4.5).
  double reacquire_max_accel_mps2 = 6.0;
  /// A track past max_reported_misses (no longer reported) is revived only by a detection at
  /// least this confident (in the Eq. 7' gate, gate_with_prediction_covariance): the gate that
  /// widens while it coasts must not let clutter keep a lost track alive.
  double revival_min_confidence = 0.3;
  double size_smoothing = 0.3;            ///< Weight of a new detection in the box-size average.
  bool class_aware = true;                ///< Only detections of the track's KITTI class associate.
  bool correct_yaw_flips = true;          ///< Flip a detection's yaw by pi when it opposes the track.

  // Fixed-lag factor graph (Sec. III-E, Eq. 11-13).
  int window_frames = 5;                  ///< Object states per track kept; the oldest is fixed.
  int solver_max_iterations = 10;
  int max_association_rounds = 3;         ///< Re-solves after removing doubly-claimed detections.
  /// The driver warns when a frame brings more detections than this: association and the solve
  /// grow with the count (a detector run at a very low threshold, a flood of clutter).
  int flood_warning_detections = 500;

  // A stream without ego poses (sensor frame): the ego's own motion shows as object motion that
  // CTRV cannot explain (a turn swings every object sideways, braking shifts it along the ray).
  // withUnknownEgoMotion() raises every class model's position noise and gate caps to these.
  double unknown_ego_sigma_xy_m_per_sqrt_s = 1.5;
  double unknown_ego_gate_max_sigma_m = 0.8;
  double unknown_ego_gate_accel_across_mps2 = 2.0;

  Ab3dmotConfig ab3dmot;

  /// Per-class models (car-like, pedestrian, cyclist; kittiEvalClass decides which).
  ClassModels classes = defaultClassModels();
  const ClassModel& model(ObjectClass cls) const;
  ClassModel& model(ObjectClass cls);
};

/// The method's documented defaults: conf = all of the above; conf-pred = Sigma_j = Gamma and
/// uniform weights; fg3dmot = additionally c_pre := 1 in the gate; ab3dmot = the Kalman baseline.
TrackerConfig trackerConfigFor(TrackerMethod method);

/// `config` for a stream whose ego poses are unknown (identity): each class model's position
/// process noise and gate caps at least the unknown_ego_* values.
TrackerConfig withUnknownEgoMotion(TrackerConfig config);

/// Throws std::invalid_argument naming the first unusable field (tracker_config_validation.cpp).
void validateTrackerConfig(const TrackerConfig& config);

}  // namespace slammot
