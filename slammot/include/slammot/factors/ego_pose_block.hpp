#pragma once
// The ego pose parameter block shared by the perception factor and the joint graph:
// double[7] = translation (x, y, z) then an Eigen quaternion (x, y, z, w), T_world_ego.

#include <array>
#include <memory>

#include <ceres/manifold.h>
#include <ceres/product_manifold.h>
#include <Eigen/Geometry>

namespace slammot {

inline constexpr int kEgoPoseSize = 7;
using EgoPoseBlock = std::array<double, kEgoPoseSize>;
using EgoPoseManifold =
    ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::EigenQuaternionManifold>;

/// Block of T_world_ego (quaternion normalised).
EgoPoseBlock toEgoPoseBlock(const Eigen::Isometry3d& T_world_ego);
/// T_world_ego of a block (quaternion normalised on the way).
Eigen::Isometry3d fromEgoPoseBlock(const double* block);
/// A fresh manifold for one ego block (pass ownership to the Problem).
std::unique_ptr<ceres::Manifold> makeEgoPoseManifold();

}  // namespace slammot
