#pragma once
// Constant turn rate and velocity (CTRV) motion model, Sec. III-C, f() of Eq. 11.
//
//   x' = x + v dt [cos(yaw) S(th) - sin(yaw) C(th)],   th = omega dt
//   y' = y + v dt [sin(yaw) S(th) + cos(yaw) C(th)],   S = sin(th)/th, C = (1 - cos th)/th
//   z' = z,  yaw' = yaw + th,  v' = v,  omega' = omega
//
// Written with S and C so omega -> 0 is a smooth limit (S -> 1, C -> 0: constant velocity); the
// series are used below |th| < 1e-4 where the closed forms lose precision.

#include <ceres/jet.h>
#include <Eigen/Core>

#include "slammot/tracking/object_state.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

/// Propagates pose (x, y, z, yaw) with velocity (v, omega) over dt_s; T is double or a ceres::Jet.
template <typename T>
void ctrvPropagate(const T* pose, const T* velocity, double dt_s, T* pose_out) {
  using std::cos;
  using std::sin;
  const T th = velocity[1] * dt_s;
  T s_th;
  T c_th;
  if (ceres::abs(th) < T(1e-4)) {
    const T th2 = th * th;
    s_th = T(1.0) - th2 / 6.0;
    c_th = th / 2.0 - th * th2 / 24.0;
  } else {
    s_th = sin(th) / th;
    c_th = (T(1.0) - cos(th)) / th;
  }
  const T step = velocity[0] * dt_s;
  const T cy = cos(pose[3]);
  const T sy = sin(pose[3]);
  pose_out[0] = pose[0] + step * (cy * s_th - sy * c_th);
  pose_out[1] = pose[1] + step * (sy * s_th + cy * c_th);
  pose_out[2] = pose[2];
  pose_out[3] = pose[3] + th;
}

/// Holonomic constant velocity, the alternative reading of the velocity block: V = (vx, vy) in the
/// world frame, z and yaw held (their random walks alone move them). AB3DMOT's model: an object's
/// motion need not follow its box heading (a pedestrian side-stepping; any object seen from an ego
/// whose motion is unknown, where a parked car drifts sideways across the sensor frame).
template <typename T>
void cvPropagate(const T* pose, const T* velocity, double dt_s, T* pose_out) {
  pose_out[0] = pose[0] + velocity[0] * dt_s;
  pose_out[1] = pose[1] + velocity[1] * dt_s;
  pose_out[2] = pose[2];
  pose_out[3] = pose[3];
}

/// CTRV, or constant velocity when `constant_velocity` (ClassModel::constant_velocity_motion).
template <typename T>
void propagateMotion(bool constant_velocity, const T* pose, const T* velocity, double dt_s,
                     T* pose_out) {
  if (constant_velocity)
    cvPropagate(pose, velocity, dt_s, pose_out);
  else
    ctrvPropagate(pose, velocity, dt_s, pose_out);
}

/// Mean prediction of the full state (yaw wrapped to [-pi, pi)).
CtrvState predictCtrv(const CtrvState& state, double dt_s);
/// The same under either motion model.
CtrvState predictMotion(const CtrvState& state, double dt_s, bool constant_velocity);
/// Signed speed along the box heading (CTRV: v; constant velocity: (vx, vy) . heading).
double speedAlongHeading(const CtrvState& state, bool constant_velocity);
/// Horizontal speed (CTRV: |v|; constant velocity: |(vx, vy)|).
double horizontalSpeed(const CtrvState& state, bool constant_velocity);

/// Square-root information of the motion factor (Eq. 11) for a step dt_s: diag(1/sigma) with
/// sigma^2 = rate^2 dt (random walk on x, y, z, yaw).
Eigen::Matrix4d ctrvMotionSqrtInformation(const CtrvNoiseConfig& noise, double dt_s);
/// Square-root information of the constant-velocity factor (Eq. 12) for a step dt_s: (v, omega)
/// random walks, or sigma_v on both of (vx, vy) under the constant-velocity model.
Eigen::Matrix2d velocitySqrtInformation(const CtrvNoiseConfig& noise, double dt_s,
                                        bool constant_velocity = false);

}  // namespace slammot
