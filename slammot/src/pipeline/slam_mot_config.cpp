#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot {

namespace {

// Every pipeline method in table order with the tracker it runs. The names are the trackers'
// (tracker_config.cpp), but for `separate`, which runs conf on odometry poses.
struct MethodEntry {
  PipelineMethod method;
  TrackerMethod tracker;
};
constexpr MethodEntry kMethods[] = {{PipelineMethod::kConf, TrackerMethod::kConf},
                                    {PipelineMethod::kConfPred, TrackerMethod::kConfPred},
                                    {PipelineMethod::kFg3dmot, TrackerMethod::kFg3dmot},
                                    {PipelineMethod::kAb3dmot, TrackerMethod::kAb3dmot},
                                    {PipelineMethod::kSeparate, TrackerMethod::kConf}};
constexpr std::string_view kSeparateName = "separate";

const MethodEntry& entryOf(PipelineMethod method) {
  for (const MethodEntry& e : kMethods)
    if (e.method == method) return e;
  return kMethods[0];
}

}  // namespace

const std::vector<PipelineMethod>& allPipelineMethods() {
  static const std::vector<PipelineMethod> all = [] {
    std::vector<PipelineMethod> v;
    for (const MethodEntry& e : kMethods) v.push_back(e.method);
    return v;
  }();
  return all;
}

std::optional<PipelineMethod> parsePipelineMethod(std::string_view name) {
  for (const MethodEntry& e : kMethods)
    if (name == toString(e.method)) return e.method;
  return std::nullopt;
}

std::string_view toString(PipelineMethod method) {
  return method == PipelineMethod::kSeparate ? kSeparateName : toString(entryOf(method).tracker);
}

bool usesJointSolve(PipelineMethod method) {
  return method == PipelineMethod::kConf || method == PipelineMethod::kConfPred ||
         method == PipelineMethod::kFg3dmot;
}

SlamMotConfig slamMotConfigFor(PipelineMethod method) {
  SlamMotConfig c;
  c.method = method;
  c.tracker = trackerConfigFor(entryOf(method).tracker);
  return c;
}

}  // namespace slammot
