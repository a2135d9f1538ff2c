#pragma once
// Adaptive correspondence threshold (KISS-ICP, Vizzo et al., RA-L 2023, Sec. III-C): sigma is the
// RMS of how far the constant-velocity prediction was off, measured as the largest displacement
// the correction causes on a point at max range:
//   delta = 2 r_max sin(theta / 2) + |t|,  (T_pred^-1 T_est = (R(theta), t)).

#include <Eigen/Geometry>

namespace slammot {

class AdaptiveThreshold {
 public:
  AdaptiveThreshold(double initial_sigma_m, double min_motion_m, double max_range_m,
                    double min_sigma_m);
  /// Adds the correction of one frame when the frame moved at least min_motion_m.
  void update(const Eigen::Isometry3d& T_pred_est, double frame_motion_m);
  /// Current sigma (m): initial_sigma until a sample exists, never below min_sigma.
  double sigma() const;

 private:
  double initial_sigma_m_;
  double min_motion_m_;
  double max_range_m_;
  double min_sigma_m_;
  double sum_sq_ = 0.0;
  int samples_ = 0;
};

}  // namespace slammot
