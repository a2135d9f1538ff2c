#pragma once
// Motion compensation of a sweep under constant body velocity.
//
// With the ego moving as T_world(t) = T_world(t_ref) * exp(xi * (t - t_ref)) (xi: body twist per
// second, [v; omega]), a point p measured in the sensor frame at its firing time t maps into the
// sensor frame at t_ref as p_ref = exp(xi * (t - t_ref)) * p.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "slammot/core/se3.hpp"

namespace slammot {

/// Writes to `out` the deskewed points[idx[k]] for every k, using time_offset_s[idx[k]] as t and
/// `reference_offset_s` as t_ref. Transforms are evaluated at the centre of 0.1 ms time bins (the
/// position error that causes is below 1 mm at highway speed). Empty `time_offset_s` or a zero
/// twist copies the points unchanged.
/// With `T_out_ref`, the points are further mapped by it (e.g. into the world) in the same pass.
/// Only every `stride`-th entry of idx is used.
void deskewPoints(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
                  const std::vector<float>& time_offset_s, const Vector6d& twist_per_s,
                  double reference_offset_s, std::vector<Eigen::Vector3f>* out,
                  const Eigen::Isometry3d& T_out_ref = Eigen::Isometry3d::Identity(),
                  int stride = 1);

}  // namespace slammot
