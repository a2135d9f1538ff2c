#include "driver/run/method_runner.hpp"

namespace slammot::driver {
namespace {

class GroundTruthPoseStage : public PoseStage {
 public:
  SharedPose step(const Frame& /*frame*/, const GroundTruthFrame& gt) override {
    SharedPose out;
    out.T_world_ego = gt.T_world_ego;
    out.valid = true;
    return out;
  }
};

}  // namespace

std::unique_ptr<PoseStage> makeGroundTruthPoseStage() {
  return std::make_unique<GroundTruthPoseStage>();
}

}  // namespace slammot::driver
