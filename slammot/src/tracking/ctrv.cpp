#include "slammot/tracking/ctrv.hpp"

#include <algorithm>
#include <cmath>

#include "slammot/core/angles.hpp"

namespace slammot {

CtrvState predictCtrv(const CtrvState& state, double dt_s) {
  return predictMotion(state, dt_s, /*constant_velocity=*/false);
}

CtrvState predictMotion(const CtrvState& state, double dt_s, bool constant_velocity) {
  CtrvState out = state;
  propagateMotion(constant_velocity, state.pose.data(), state.velocity.data(), dt_s,
                  out.pose.data());
  out.pose[3] = wrapAngle(out.pose[3]);
  return out;
}

double speedAlongHeading(const CtrvState& state, bool constant_velocity) {
  if (!constant_velocity) return state.velocity[0];
  return state.velocity[0] * std::cos(state.pose[3]) + state.velocity[1] * std::sin(state.pose[3]);
}

double horizontalSpeed(const CtrvState& state, bool constant_velocity) {
  return constant_velocity ? std::hypot(state.velocity[0], state.velocity[1])
                           : std::abs(state.velocity[0]);
}

Eigen::Matrix4d ctrvMotionSqrtInformation(const CtrvNoiseConfig& noise, double dt_s) {
  const double sdt = std::sqrt(std::max(dt_s, 1e-3));  // a zero step would be infinitely stiff
  Eigen::Vector4d sigma(noise.sigma_xy_m_per_sqrt_s, noise.sigma_xy_m_per_sqrt_s,
                        noise.sigma_z_m_per_sqrt_s, noise.sigma_yaw_rad_per_sqrt_s);
  return (sigma * sdt).cwiseInverse().asDiagonal();
}

Eigen::Matrix2d velocitySqrtInformation(const CtrvNoiseConfig& noise, double dt_s,
                                        bool constant_velocity) {
  const double sdt = std::sqrt(std::max(dt_s, 1e-3));
  const double second =
      constant_velocity ? noise.sigma_v_mps_per_sqrt_s : noise.sigma_omega_radps_per_sqrt_s;
  Eigen::Vector2d sigma(noise.sigma_v_mps_per_sqrt_s, second);
  return (sigma * sdt).cwiseInverse().asDiagonal();
}

}  // namespace slammot
