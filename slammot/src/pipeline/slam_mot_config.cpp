#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot {

std::optional<PipelineMethod> parsePipelineMethod(std::string_view name) {
  if (name == "conf") return PipelineMethod::kConf;
  if (name == "conf-pred") return PipelineMethod::kConfPred;
  if (name == "fg3dmot") return PipelineMethod::kFg3dmot;
  if (name == "ab3dmot") return PipelineMethod::kAb3dmot;
  if (name == "separate") return PipelineMethod::kSeparate;
  return std::nullopt;
}

std::string_view toString(PipelineMethod method) {
  switch (method) {
    case PipelineMethod::kConf: return "conf";
    case PipelineMethod::kConfPred: return "conf-pred";
    case PipelineMethod::kFg3dmot: return "fg3dmot";
    case PipelineMethod::kAb3dmot: return "ab3dmot";
    case PipelineMethod::kSeparate: return "separate";
  }
  return "conf";
}

bool usesJointSolve(PipelineMethod method) {
  return method == PipelineMethod::kConf || method == PipelineMethod::kConfPred ||
         method == PipelineMethod::kFg3dmot;
}

SlamMotConfig slamMotConfigFor(PipelineMethod method) {
  SlamMotConfig c;
  c.method = method;
  switch (method) {
    case PipelineMethod::kConf: c.tracker = trackerConfigFor(TrackerMethod::kConf); break;
    case PipelineMethod::kConfPred: c.tracker = trackerConfigFor(TrackerMethod::kConfPred); break;
    case PipelineMethod::kFg3dmot: c.tracker = trackerConfigFor(TrackerMethod::kFg3dmot); break;
    case PipelineMethod::kAb3dmot: c.tracker = trackerConfigFor(TrackerMethod::kAb3dmot); break;
    case PipelineMethod::kSeparate: c.tracker = trackerConfigFor(TrackerMethod::kConf); break;
  }
  return c;
}

}  // namespace slammot
