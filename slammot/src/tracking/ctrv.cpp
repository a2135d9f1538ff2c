#include "slammot/tracking/ctrv.hpp"

#include <algorithm>
#include <cmath>

#include "slammot/core/angles.hpp"

namespace slammot {

CtrvState predictCtrv(const CtrvState& state, double dt_s) {
  CtrvState out = state;
  ctrvPropagate(state.pose.data(), state.velocity.data(), dt_s, out.pose.data());
  out.pose[3] = wrapAngle(out.pose[3]);
  return out;
}

Eigen::Matrix4d ctrvMotionSqrtInformation(const CtrvNoiseConfig& noise, double dt_s) {
  const double sdt = std::sqrt(std::max(dt_s, 1e-3));  // a zero step would be infinitely stiff
  Eigen::Vector4d sigma(noise.sigma_xy_m_per_sqrt_s, noise.sigma_xy_m_per_sqrt_s,
                        noise.sigma_z_m_per_sqrt_s, noise.sigma_yaw_rad_per_sqrt_s);
  return (sigma * sdt).cwiseInverse().asDiagonal();
}

Eigen::Matrix2d velocitySqrtInformation(const CtrvNoiseConfig& noise, double dt_s) {
  const double sdt = std::sqrt(std::max(dt_s, 1e-3));
  Eigen::Vector2d sigma(noise.sigma_v_mps_per_sqrt_s, noise.sigma_omega_radps_per_sqrt_s);
  return (sigma * sdt).cwiseInverse().asDiagonal();
}

}  // namespace slammot
