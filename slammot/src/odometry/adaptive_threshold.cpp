#include "slammot/odometry/adaptive_threshold.hpp"

#include <algorithm>
#include <cmath>

#include "slammot/core/se3.hpp"

namespace slammot {

AdaptiveThreshold::AdaptiveThreshold(double initial_sigma_m, double min_motion_m,
                                     double max_range_m, double min_sigma_m)
    : initial_sigma_m_(initial_sigma_m),
      min_motion_m_(min_motion_m),
      max_range_m_(max_range_m),
      min_sigma_m_(min_sigma_m) {}

void AdaptiveThreshold::update(const Eigen::Isometry3d& T_pred_est, double frame_motion_m) {
  if (!(frame_motion_m >= min_motion_m_) || !isValidPose(T_pred_est)) return;
  const double theta = rotationAngle(T_pred_est);
  const double delta = 2.0 * max_range_m_ * std::sin(0.5 * theta) + T_pred_est.translation().norm();
  sum_sq_ += delta * delta;
  ++samples_;
}

double AdaptiveThreshold::sigma() const {
  const double s = samples_ == 0 ? initial_sigma_m_ : std::sqrt(sum_sq_ / samples_);
  return std::max(s, min_sigma_m_);
}

}  // namespace slammot
