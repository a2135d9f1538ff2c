#pragma once
// Configuration of the tracker (Sec. III-C..III-E) and of the baselines built from its parts.
// Every field carries its unit; trackerConfigFor() gives each method's documented defaults. The
// YAML keys stay flat (`tracker.beta`, not `tracker.confidence.beta`): the groups are C++ only.

#include <optional>
#include <string_view>

#include "slammot/core/object_class.hpp"
#include "slammot/tracking/class_model.hpp"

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

/// AB3DMOT's parameters (Weng et al., IROS 2020, Sec. IV: IoU_min = 0.01, Age_max = 2, F_min = 3;
/// github.com/xinshuoweng/AB3DMOT configs/KITTI.yml max_age 2, min_hits 3; Kalman P, Q, R as in
/// AB3DMOT_libs/kalman_filter.py).
struct Ab3dmotConfig {
  int min_hits = 3;        ///< Hits before a track is reported (all tracks in the first frames).
  int max_age_frames = 2;  ///< A track is deleted after this many frames without update.
  double iou_threshold = 0.01;         ///< Minimum 3D IoU of an accepted Hungarian pair.
  double init_pos_variance = 10.0;     ///< P of (x,y,z,yaw,l,w,h).
  double init_vel_variance = 10000.0;  ///< P of (vx,vy,vz), per frame^2.
  double process_pos_variance = 1.0;   ///< Q of (x,y,z,yaw,l,w,h).
  double process_vel_variance = 0.01;  ///< Q of (vx,vy,vz).
  double measurement_variance = 1.0;   ///< R, all seven measured components.
};

/// Confidences (Eq. 1, 5; docs/method.md): c_pre's filter and the detection covariance from c_det.
struct ConfidenceConfig {
  double alpha = 0.03;                    ///< Prediction-confidence filter rate.
  double beta = 80.0;                     ///< Sigma_j = Gamma (1 - c_det) beta.
  double min_covariance_scale = 1.0;      ///< Clamp of (1 - c_det) beta: Sigma never below Gamma.
  double max_covariance_scale = 80.0;     ///< Clamp from above (c_det = 0).
  bool use_prediction_confidence = true;  ///< c_pre scales the gate (false: c_pre := 1 in Eq. 7).
  bool use_detection_covariance = true;   ///< Sigma_j from c_det (false: Sigma_j = Gamma).
  bool weight_by_detection_confidence = true;  ///< Mixture weight w_j = c_det (false: w_j = 1).
};

/// Which detection a track may take (Eq. 7, 7'; prediction_gate.hpp).
struct GateConfig {
  double gate_sigma = 6.5;  ///< Association when c_pre ||.||^2 < gate_sigma (Eq. 7).
  /// Gate on the track's covariance (prediction_gate.hpp, Eq. 7') at the predicted state instead
  /// of Eq. 7's c_pre ||Sigma_j^-1/2 e||^2 < gate_sigma at the solution: far fewer ID switches
  /// on the simulated scenarios (figures: eval/BENCHMARKS.md, "Figures moved from core comments").
  bool gate_with_prediction_covariance = true;
  double prediction_gate_chi2 =
      18.47;  ///< chi^2 of 4 dof at 99.9 % (detector bias is heavy-tailed).
  double prediction_gate_min_c_pre = 0.5;  ///< c_pre floor in Eq. 7': a ghost's decaying c_pre
                                           ///< must not widen the gate without bound.
  /// A track past max_reported_misses (no longer reported) is revived only by a detection at
  /// least this confident (in the Eq. 7' gate, gate_with_prediction_covariance): the gate that
  /// widens while it coasts must not let clutter keep a lost track alive.
  double revival_min_confidence = 0.3;
};

/// Track management (Sec. III-D, last paragraph); the per-class life cycle is in ClassModel.
struct LifecycleConfig {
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
  /// coast [m/s^2] (0.6 g, a hard stop): a track that re-acquires the next car of a parked row
  /// must not leave at 20 m/s and hop along the row (figures: eval/BENCHMARKS.md).
  double reacquire_max_accel_mps2 = 6.0;
  double size_smoothing = 0.3;  ///< Weight of a new detection in the box-size average.
  /// A reported track's score (trackScore) drops by this per consecutive miss [raw score units].
  /// Chosen on the KITTI training sequences outside val (eval/BENCHMARKS.md, session 7).
  double score_drop_per_miss = 1.0;
  /// Frames the output waits for (fixed_lag_output.hpp): a track is reported from its first
  /// frame once it is confirmed within them, and a coast that ends the track is not reported.
  /// 0: online, each frame's output as the frame is processed. 3 covers confirm_hits' hidden
  /// frames and a reported coast (chosen on the KITTI tuning split: eval/BENCHMARKS.md).
  int output_lag_frames = 3;
  bool class_aware = true;        ///< Only detections of the track's KITTI class associate.
  bool correct_yaw_flips = true;  ///< Flip a detection's yaw by pi when it opposes the track.
};

/// The fixed-lag factor graph (Sec. III-E, Eq. 11-13).
struct WindowConfig {
  int window_frames = 5;  ///< Object states per track kept; the oldest is fixed.
  int solver_max_iterations = 10;
  int max_association_rounds = 3;  ///< Re-solves after removing doubly-claimed detections.
  /// The driver warns when a frame brings more detections than this: association and the solve
  /// grow with the count (a detector run at a very low threshold, a flood of clutter).
  int flood_warning_detections = 500;
};

/// A stream without ego poses (sensor frame): the ego's own motion shows as object motion that
/// CTRV cannot explain (a turn swings every object sideways, braking shifts it along the ray).
/// withUnknownEgoMotion() raises every class model's position noise and gate caps to these and
/// switches it to constant velocity. YAML
/// keys: tracker.unknown_ego_<field>.
struct UnknownEgoConfig {
  double sigma_xy_m_per_sqrt_s = 1.5;
  double gate_max_sigma_m = 0.8;
  double gate_accel_across_mps2 = 2.0;
  /// Every class on the holonomic constant-velocity model: a static object's apparent motion
  /// (minus the ego's) does not follow its box heading (chosen on the tuning split:
  /// eval/BENCHMARKS.md, "Sensor frame: constant velocity").
  bool constant_velocity_motion = true;
};

struct TrackerConfig {
  TrackerMethod method = TrackerMethod::kConf;
  ConfidenceConfig confidence;
  GateConfig gate;
  LifecycleConfig lifecycle;
  WindowConfig window;
  UnknownEgoConfig unknown_ego;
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
/// process noise and gate caps at least the unknown_ego values, and constant velocity if it says
/// so.
TrackerConfig withUnknownEgoMotion(TrackerConfig config);

/// Throws std::invalid_argument naming the first unusable field (tracker_config_validation.cpp).
void validateTrackerConfig(const TrackerConfig& config);

}  // namespace slammot
