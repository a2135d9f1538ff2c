#pragma once
// Which object tracks the joint graph lets move the ego (issue 19 item 2; docs/method.md, "Object
// evidence the ego trusts"). A detector's box centre error depends on which faces of the object the
// sensor sees (it is pulled toward them, and it is larger along the line of sight than across it),
// i.e. on the aspect: the direction the sensor is seen from in the object's own frame. Seen from a
// steady aspect the error is an offset the track absorbs; when the aspect turns (the ego passing a
// parked car, an oncoming car going by, a truck turning in front of the ego) the error moves with
// it and reads as motion of the object, which the joint graph would otherwise explain in part by
// moving the ego. Such a track is estimated on the ego but does not move it.

#include <functional>
#include <optional>

#include <ceres/problem.h>
#include <Eigen/Core>

#include "slammot/tracking/track.hpp"

namespace slammot {

/// The aspect: direction from the object to the sensor in the x-y plane, in the object's frame
/// (rad, (-pi, pi], 0 = seen from straight ahead of it); pi - yaw when the two coincide in x-y.
double aspectAngle(const Eigen::Vector3d& sensor_world, const ObjectPoseBlock& object_pose);

/// Where the sensor was at a frame of the window (world frame); nullopt when unknown.
using SensorAtFrame = std::function<std::optional<Eigen::Vector3d>(int frame_index)>;

/// The largest change of `track`'s aspect between its newest state and each older window state
/// with an associated detection (rad, in [0, pi]); 0 when no such pair is known.
double aspectChange(const Track& track, const SensorAtFrame& sensor_at);

/// Maps an ego block to its constant copy in the problem (nullptr: not an ego block).
using HeldEgoBlock = std::function<double*(const double* ego_block)>;

/// Re-binds every residual block between an object pose of `track` and an ego block (one for which
/// `held_block` gives a copy) to that copy, with the same cost and loss function: the track is
/// then estimated on the ego but does not move it. The cost functions are shared, not copied (the
/// problem counts their uses), so pointers others hold to them stay valid. Returns the number of
/// blocks re-bound.
int holdEgoOfTrack(ceres::Problem& problem, const Track& track, const HeldEgoBlock& held_block);

}  // namespace slammot
