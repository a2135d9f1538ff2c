#include <stdexcept>
#include <utility>

#include "driver/run/flood_watch.hpp"
#include "driver/run/method_runner.hpp"
#include "slammot/pipeline/slam_mot.hpp"

namespace slammot::driver {
namespace {

class SlamMotRunner : public MethodRunner {
 public:
  SlamMotRunner(std::string name, SlamMotConfig config, bool poses_given, std::string stream)
      : name_(std::move(name)),
        poses_given_(poses_given),
        flood_(std::move(stream), config.tracker.window.flood_warning_detections),
        pipeline_(std::move(config)) {}

  const std::string& name() const override { return name_; }
  bool usesSharedPose() const override { return poses_given_; }
  int outputLagFrames() const override {
    return pipeline_.config().tracker.lifecycle.output_lag_frames;
  }

  MethodStep step(const Frame& frame, const SharedPose& shared) override {
    flood_.observe(frame.index, frame.detections.size());
    SlamMotFrameResult r = pipeline_.process(frame, poses_given_ ? &shared.T_world_ego : nullptr);
    MethodStep out;
    out.T_world_ego = r.T_world_ego;
    out.tracks = std::move(r.tracks);  // reported only (SlamMot applies max_reported_misses)
    out.unreported = std::move(r.unreported);
    out.revisions = std::move(r.revisions);
    out.timings.odometry_ms = r.timings.odometry_ms;
    out.timings.association_ms = r.timings.association_ms;
    out.timings.solve_ms = r.timings.solve_ms;
    out.timings.core_ms = r.timings.core_ms;
    out.ego_covariance = r.ego_covariance;
    return out;
  }

  std::vector<Eigen::Vector3f> staticMap() const override {
    return poses_given_ ? std::vector<Eigen::Vector3f>{} : pipeline_.staticMapPoints();
  }

 private:
  std::string name_;
  bool poses_given_;
  FloodWatch flood_;
  SlamMot pipeline_;
};

}  // namespace

std::unique_ptr<MethodRunner> makeMethodRunner(const MethodSetup& setup, bool poses_given,
                                               std::string stream) {
  return std::make_unique<SlamMotRunner>(setup.name(), setup.config, poses_given,
                                         std::move(stream));
}

std::unique_ptr<MethodRunner> makeMethodRunner(const std::string& method, bool poses_given) {
  const auto pipeline_method = parsePipelineMethod(method);
  if (!pipeline_method) throw std::invalid_argument("unknown method '" + method + "'");
  return makeMethodRunner(MethodSetup{*pipeline_method, slamMotConfigFor(*pipeline_method)},
                          poses_given);
}

}  // namespace slammot::driver
