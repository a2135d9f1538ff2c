#include "slammot/factors/ego_pose_block.hpp"

namespace slammot {

EgoPoseBlock toEgoPoseBlock(const Eigen::Isometry3d& T_world_ego) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(T_world_ego.rotation()).normalized();
  const Eigen::Vector3d t = T_world_ego.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

Eigen::Isometry3d fromEgoPoseBlock(const double* block) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(block[6], block[3], block[4], block[5]).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Eigen::Vector3d(block[0], block[1], block[2]);
  return T;
}

std::unique_ptr<ceres::Manifold> makeEgoPoseManifold() {
  return std::make_unique<EgoPoseManifold>();
}

}  // namespace slammot
