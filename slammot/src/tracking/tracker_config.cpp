#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

std::optional<TrackerMethod> parseTrackerMethod(std::string_view name) {
  if (name == "conf") return TrackerMethod::kConf;
  if (name == "conf-pred") return TrackerMethod::kConfPred;
  if (name == "fg3dmot") return TrackerMethod::kFg3dmot;
  if (name == "ab3dmot") return TrackerMethod::kAb3dmot;
  return std::nullopt;
}

std::string_view toString(TrackerMethod method) {
  switch (method) {
    case TrackerMethod::kConf: return "conf";
    case TrackerMethod::kConfPred: return "conf-pred";
    case TrackerMethod::kFg3dmot: return "fg3dmot";
    case TrackerMethod::kAb3dmot: return "ab3dmot";
  }
  return "conf";
}

ClassModels defaultClassModels() {
  ClassModels m;  // car: the values tuned on the simulated vehicles
  m.pedestrian = m.car;
  m.cyclist = m.car;
  return m;
}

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

TrackerConfig trackerConfigFor(TrackerMethod method) {
  TrackerConfig c;
  c.method = method;
  switch (method) {
    case TrackerMethod::kConf:
      break;
    case TrackerMethod::kConfPred:
      c.use_detection_covariance = false;
      c.weight_by_detection_confidence = false;
      break;
    case TrackerMethod::kFg3dmot:
      c.use_detection_covariance = false;
      c.weight_by_detection_confidence = false;
      c.use_prediction_confidence = false;
      c.gate_with_prediction_covariance = false;  // as published: Eq. 7 gate on Gamma
      break;
    case TrackerMethod::kAb3dmot:
      c.use_detection_covariance = false;
      c.weight_by_detection_confidence = false;
      c.use_prediction_confidence = false;
      for (ClassModel* m : {&c.classes.car, &c.classes.pedestrian, &c.classes.cyclist})
        m->max_reported_misses = c.ab3dmot.max_age_frames - 1;  // its own output rule
      break;
  }
  return c;
}

}  // namespace slammot
