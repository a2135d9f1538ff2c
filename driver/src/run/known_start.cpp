#include <stdexcept>

#include "driver/run/method_evaluation.hpp"

namespace slammot::driver {

// The estimate lives in the method's own world frame (odometry starts at identity); the known
// start puts its first pose on the ground truth's first pose, with no other fitting.
Eigen::Isometry3d knownStartAlignment(const RunRecord& run, const MethodRecord& method) {
  if (run.stream.gt.empty() || method.estimate.empty()) return Eigen::Isometry3d::Identity();
  return run.stream.gt.front().T_world_ego * method.estimate.front().T_world_ego.inverse();
}

}  // namespace slammot::driver
