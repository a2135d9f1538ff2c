#include "slammot/tracking/tracker_config.hpp"

#include <algorithm>
#include <utility>

namespace slammot {

namespace {

// The one table of tracker names (the pipeline's table builds on it: slam_mot_config.cpp).
constexpr std::pair<TrackerMethod, std::string_view> kTrackerNames[] = {
    {TrackerMethod::kConf, "conf"},
    {TrackerMethod::kConfPred, "conf-pred"},
    {TrackerMethod::kFg3dmot, "fg3dmot"},
    {TrackerMethod::kAb3dmot, "ab3dmot"}};

}  // namespace

std::optional<TrackerMethod> parseTrackerMethod(std::string_view name) {
  for (const auto& [method, method_name] : kTrackerNames)
    if (name == method_name) return method;
  return std::nullopt;
}

std::string_view toString(TrackerMethod method) {
  for (const auto& [m, name] : kTrackerNames)
    if (m == method) return name;
  return "conf";
}

ClassModels defaultClassModels() {
  ClassModels m;  // car: the values tuned on the simulated vehicles
  // Tuned on the KITTI training sequences outside val (eval/BENCHMARKS.md): the mean c_det of
  // a persistent false positive (PointRCNN, sigmoid) stays below that of a true object.
  m.car.report_min_mean_confidence = 0.7;
  // Pedestrians and cyclists start from the car's model.
  m.pedestrian = m.car;
  m.cyclist = m.car;
  // A pedestrian's box centre is far better defined than a car's (PointRCNN on the tuning split;
  // the car's model is about twice its measured sigma, to cover the heavy tails; figures in
  // eval/BENCHMARKS.md, "Figures moved from core comments"); the car's noise let every track in
  // a crowd reach its neighbours' detections. Pedestrians also sidestep as readily as they brake.
  // Chosen on the school-crossing scenario and the tuning split (eval/BENCHMARKS.md, session 5).
  m.pedestrian.detection_noise = {0.16, 0.12, 0.12, 0.35};
  m.pedestrian.prediction_gate_max_sigma_m = 0.3;
  m.pedestrian.prediction_gate_accel_along_mps2 = 1.0;
  m.pedestrian.prediction_gate_accel_across_mps2 = 1.0;
  // Cyclists likewise (their measured sigmas: eval/BENCHMARKS.md).
  m.cyclist.detection_noise = {0.15, 0.10, 0.15, 0.20};
  // PointRCNN's cyclist ghosts come in short chains that three hits confirm; with the lagged
  // output a true cyclist loses no frame to the fourth (train-minus-val, eval/BENCHMARKS.md).
  m.cyclist.confirm_hits = 4;
  // Duplicate merging (duplicate_tracks.hpp) pays in a crowd (school-crossing) but not along
  // parked rows, where the identity it restores counts as a switch (eval/BENCHMARKS.md).
  m.car.duplicate_min_bev_iou = 0.0;
  return m;
}

namespace {

/// Methods that do not use the detection confidence report by the hit rules alone.
void reportWithoutDetectionConfidence(TrackerConfig& c) {
  for (ClassModel* m : {&c.classes.car, &c.classes.pedestrian, &c.classes.cyclist})
    m->report_min_mean_confidence = 0.0;
}

}  // namespace

const ClassModel& TrackerConfig::model(ObjectClass cls) const {
  switch (kittiEvalClass(cls)) {
    case ObjectClass::kPedestrian: return classes.pedestrian;
    case ObjectClass::kCyclist: return classes.cyclist;
    default: return classes.car;
  }
}

ClassModel& TrackerConfig::model(ObjectClass cls) {
  return const_cast<ClassModel&>(static_cast<const TrackerConfig&>(*this).model(cls));
}

TrackerConfig withUnknownEgoMotion(TrackerConfig c) {
  for (ClassModel* m : {&c.classes.car, &c.classes.pedestrian, &c.classes.cyclist}) {
    double& q = m->process_noise.sigma_xy_m_per_sqrt_s;
    q = std::max(q, c.unknown_ego.sigma_xy_m_per_sqrt_s);
    m->prediction_gate_max_sigma_m =
        std::max(m->prediction_gate_max_sigma_m, c.unknown_ego.gate_max_sigma_m);
    m->prediction_gate_accel_across_mps2 =
        std::max(m->prediction_gate_accel_across_mps2, c.unknown_ego.gate_accel_across_mps2);
    if (c.unknown_ego.constant_velocity_motion) m->constant_velocity_motion = true;
  }
  return c;
}

TrackerConfig trackerConfigFor(TrackerMethod method) {
  TrackerConfig c;
  c.method = method;
  switch (method) {
    case TrackerMethod::kConf: break;
    case TrackerMethod::kConfPred:
      c.confidence.use_detection_covariance = false;
      c.confidence.weight_by_detection_confidence = false;
      reportWithoutDetectionConfidence(c);
      break;
    case TrackerMethod::kFg3dmot:
      c.confidence.use_detection_covariance = false;
      c.confidence.weight_by_detection_confidence = false;
      c.confidence.use_prediction_confidence = false;
      c.gate.gate_with_prediction_covariance = false;  // as published: Eq. 7 gate on Gamma
      reportWithoutDetectionConfidence(c);
      for (ClassModel* m : {&c.classes.car, &c.classes.pedestrian, &c.classes.cyclist})
        m->duplicate_min_bev_iou = 0.0;
      break;
    case TrackerMethod::kAb3dmot:
      c.confidence.use_detection_covariance = false;
      c.confidence.weight_by_detection_confidence = false;
      c.confidence.use_prediction_confidence = false;
      reportWithoutDetectionConfidence(c);
      for (ClassModel* m : {&c.classes.car, &c.classes.pedestrian, &c.classes.cyclist}) {
        m->max_reported_misses = c.ab3dmot.max_age_frames - 1;  // its own output rule
        m->duplicate_min_bev_iou = 0.0;
      }
      break;
  }
  return c;
}

}  // namespace slammot
