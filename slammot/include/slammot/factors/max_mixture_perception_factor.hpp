#pragma once
// Max-mixture object perception factor (Eq. 2-7 and 10; Olson & Agarwal 2012; Poschmann et al.
// 2020, FG-3DMOT). Parameter blocks: object pose O_k = (x, y, z, yaw) in the world (4) and the ego
// pose X_E = (t, q) of the frame the detections are expressed in (7, ego_pose_block.hpp).
//
// Component j is a detection Z_j = (p_j, yaw_j) in the ego frame with covariance Sigma_j and weight
// w_j, c_j = w_j det(Sigma_j^{-1/2}) (Eq. 3). Its error is O - X_E Z_j (Eq. 10), written in the ego
// frame so Sigma_j applies as given:
//   e_j = [ R_E^T (O_xyz - t_E) - p_j ;  angle(R_E h(yaw_j) -> h(O_yaw)) ]          (4)
// and its residual, with the normalisation as an extra dimension (Eq. 6):
//   r_j = [ sqrt(-2 ln(c_j / c_max)) ;  Sigma_j^{-1/2} e_j ]                          (5)
// so 0.5 ||r_j||^2 = -ln c_j + 0.5 ||Sigma_j^{-1/2} e_j||^2 + ln c_max (Eq. 5). Each evaluation
// uses j* = argmin_j ||r_j||^2 (association may change during the solve). The gate of Eq. 7,
// c_pre ||Sigma_j*^{-1/2} e_j*||^2 < sigma, is the mixture's null component: outside it the
// residual is [sqrt(n_j*^2 + sigma / c_pre); 0; 0; 0; 0] (continuous at the gate, zero Jacobian),
// i.e. the track is left to its motion model.

#include <vector>

#include <ceres/sized_cost_function.h>
#include <Eigen/Core>

#include "slammot/core/box3.hpp"

namespace slammot {

/// One mixture component: a detection in the ego block's frame.
struct PerceptionComponent {
  int detection_index = -1;  ///< Index in the frame's detection list.
  Eigen::Vector3d center_ego_m = Eigen::Vector3d::Zero();
  double yaw_ego_rad = 0.0;
  Eigen::Matrix4d sqrt_information = Eigen::Matrix4d::Identity();  ///< Sigma_j^{-1/2} (upper).
  double log_c = 0.0;  ///< ln c_j = ln w_j + ln det(Sigma_j^{-1/2}).
};

/// Component of a detection box (ego frame) with covariance Sigma_ego and mixture weight w > 0.
PerceptionComponent makePerceptionComponent(int detection_index, const Box3& box_ego,
                                            const Eigen::Matrix4d& Sigma_ego, double weight);

class MaxMixturePerceptionFactor : public ceres::SizedCostFunction<5, 4, 7> {
 public:
  /// `components` must not be empty; `c_pre` > 0 is the prediction confidence in the gate (1 when
  /// the method ignores it), `gate_sigma` the sigma of Eq. 7.
  MaxMixturePerceptionFactor(std::vector<PerceptionComponent> components, double c_pre,
                             double gate_sigma);
  static MaxMixturePerceptionFactor* Create(std::vector<PerceptionComponent> components,
                                            double c_pre, double gate_sigma);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  struct Selection {
    int component = -1;       ///< Index into components(); -1 when the selected one is gated out.
    int best_component = -1;  ///< argmin_j ||r_j||^2, gated or not.
    double mahalanobis_sq = 0.0;  ///< ||Sigma_j*^{-1/2} e_j*||^2.
    double gated_cost = 0.0;      ///< c_pre * mahalanobis_sq (Eq. 7, compared with sigma).
  };
  Selection select(const double* pose, const double* ego) const;

  const std::vector<PerceptionComponent>& components() const { return components_; }
  double cPre() const { return c_pre_; }

 private:
  std::vector<PerceptionComponent> components_;
  std::vector<double> normalisation_;  ///< sqrt(-2 ln(c_j / c_max)) per component.
  double c_pre_;
  double gate_sigma_;
};

}  // namespace slammot
