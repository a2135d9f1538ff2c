#include "slammot/factors/max_mixture_perception_factor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <ceres/jet.h>
#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace slammot {
namespace {

/// e_j of the header (4), for double or Jet.
template <typename T>
Eigen::Matrix<T, 4, 1> componentError(const PerceptionComponent& c, const T* pose, const T* ego) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const Eigen::Quaternion<T> q_world_ego(ego[6], ego[3], ego[4], ego[5]);
  const Eigen::Matrix<T, 3, 1> t_world_ego(ego[0], ego[1], ego[2]);
  const Eigen::Matrix<T, 3, 1> p_world(pose[0], pose[1], pose[2]);
  Eigen::Matrix<T, 4, 1> e;
  e.template head<3>() =
      q_world_ego.conjugate() * (p_world - t_world_ego) - c.center_ego_m.cast<T>();
  const Eigen::Matrix<T, 3, 1> h_ego(T(std::cos(c.yaw_ego_rad)), T(std::sin(c.yaw_ego_rad)),
                                     T(0.0));
  const Eigen::Matrix<T, 3, 1> h_world = q_world_ego * h_ego;
  const T co = cos(pose[3]);
  const T so = sin(pose[3]);
  e(3) = atan2(h_world.x() * so - h_world.y() * co, h_world.x() * co + h_world.y() * so);
  return e;
}

}  // namespace

PerceptionComponent makePerceptionComponent(int detection_index, const Box3& box_ego,
                                            const Eigen::Matrix4d& Sigma_ego, double weight) {
  if (!(weight > 0.0)) throw std::invalid_argument("perception component weight must be > 0");
  PerceptionComponent c;
  c.detection_index = detection_index;
  c.center_ego_m = box_ego.center_m;
  c.yaw_ego_rad = box_ego.yaw_rad;
  const Eigen::LLT<Eigen::Matrix4d> llt(Sigma_ego.inverse());
  if (llt.info() != Eigen::Success) throw std::invalid_argument("detection covariance not SPD");
  c.sqrt_information = llt.matrixL().transpose();  // L^T: (L^T e)^T (L^T e) = e^T Sigma^-1 e
  c.log_c = std::log(weight) + c.sqrt_information.diagonal().array().log().sum();
  return c;
}

MaxMixturePerceptionFactor::MaxMixturePerceptionFactor(std::vector<PerceptionComponent> components,
                                                       double c_pre, double gate_sigma)
    : components_(std::move(components)), c_pre_(c_pre), gate_sigma_(gate_sigma) {
  if (components_.empty()) throw std::invalid_argument("max-mixture factor needs a component");
  if (!(c_pre_ > 0.0)) throw std::invalid_argument("prediction confidence must be > 0");
  double log_c_max = -std::numeric_limits<double>::infinity();
  for (const auto& c : components_) log_c_max = std::max(log_c_max, c.log_c);
  normalisation_.reserve(components_.size());
  for (const auto& c : components_) {
    normalisation_.push_back(std::sqrt(std::max(0.0, 2.0 * (log_c_max - c.log_c))));  // Eq. 6
  }
}

MaxMixturePerceptionFactor* MaxMixturePerceptionFactor::Create(
    std::vector<PerceptionComponent> components, double c_pre, double gate_sigma) {
  return new MaxMixturePerceptionFactor(std::move(components), c_pre, gate_sigma);
}

MaxMixturePerceptionFactor::Selection MaxMixturePerceptionFactor::select(const double* pose,
                                                                         const double* ego) const {
  Selection s;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < components_.size(); ++j) {
    const Eigen::Vector4d r =
        components_[j].sqrt_information * componentError(components_[j], pose, ego);
    const double d2 = r.squaredNorm();
    const double total = normalisation_[j] * normalisation_[j] + d2;  // Eq. 6
    if (total < best) {  // strict: ties keep the lower index
      best = total;
      s.best_component = static_cast<int>(j);
      s.mahalanobis_sq = d2;
    }
  }
  s.gated_cost = c_pre_ * s.mahalanobis_sq;
  s.component = s.gated_cost < gate_sigma_ ? s.best_component : -1;  // Eq. 7
  return s;
}

bool MaxMixturePerceptionFactor::Evaluate(double const* const* parameters, double* residuals,
                                          double** jacobians) const {
  const double* pose = parameters[0];
  const double* ego = parameters[1];
  const Selection s = select(pose, ego);
  const int j_best = s.best_component;
  if (s.component < 0) {
    // Null component: constant cost, the track follows its motion model.
    const double n = normalisation_[j_best];
    residuals[0] = std::sqrt(n * n + gate_sigma_ / c_pre_);
    std::fill(residuals + 1, residuals + 5, 0.0);
    if (jacobians != nullptr) {
      if (jacobians[0] != nullptr) std::fill(jacobians[0], jacobians[0] + 5 * 4, 0.0);
      if (jacobians[1] != nullptr) std::fill(jacobians[1], jacobians[1] + 5 * 7, 0.0);
    }
    return true;
  }
  const PerceptionComponent& c = components_[s.component];
  residuals[0] = normalisation_[s.component];
  if (jacobians == nullptr || (jacobians[0] == nullptr && jacobians[1] == nullptr)) {
    Eigen::Map<Eigen::Vector4d>(residuals + 1) = c.sqrt_information * componentError(c, pose, ego);
    return true;
  }
  using Jet = ceres::Jet<double, 11>;
  Jet pose_j[4];
  Jet ego_j[7];
  for (int i = 0; i < 4; ++i) pose_j[i] = Jet(pose[i], i);
  for (int i = 0; i < 7; ++i) ego_j[i] = Jet(ego[i], 4 + i);
  const Eigen::Matrix<Jet, 4, 1> r =
      c.sqrt_information.cast<Jet>() * componentError(c, pose_j, ego_j);
  for (int row = 0; row < 4; ++row) residuals[1 + row] = r(row).a;
  if (jacobians[0] != nullptr) {
    std::fill(jacobians[0], jacobians[0] + 4, 0.0);  // the normalisation row is constant
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) jacobians[0][(row + 1) * 4 + col] = r(row).v[col];
  }
  if (jacobians[1] != nullptr) {
    std::fill(jacobians[1], jacobians[1] + 7, 0.0);
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 7; ++col) jacobians[1][(row + 1) * 7 + col] = r(row).v[4 + col];
  }
  return true;
}

}  // namespace slammot
