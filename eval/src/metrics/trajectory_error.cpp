#include "eval/metrics/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "slammot/core/se3.hpp"

namespace slammot::eval {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void check(const Trajectory& gt, const Trajectory& est) {
  if (gt.empty() || est.empty()) throw std::invalid_argument("trajectory error: empty trajectory");
  if (gt.size() != est.size())
    throw std::invalid_argument("trajectory error: " + std::to_string(gt.size()) +
                                " ground-truth poses but " + std::to_string(est.size()) +
                                " estimated");
  for (std::size_t i = 0; i < gt.size(); ++i)
    if (!isValidPose(gt[i].T_world_ego) || !isValidPose(est[i].T_world_ego))
      throw std::invalid_argument("trajectory error: invalid pose at index " + std::to_string(i));
}

// Distance travelled along the ground truth up to each pose.
std::vector<double> pathLengths(const Trajectory& gt) {
  std::vector<double> d(gt.size(), 0.0);
  for (std::size_t i = 1; i < gt.size(); ++i)
    d[i] =
        d[i - 1] + (gt[i].T_world_ego.translation() - gt[i - 1].T_world_ego.translation()).norm();
  return d;
}

// Error of the relative motion i -> j: (gt_i^-1 gt_j)^-1 (est_i^-1 est_j).
Eigen::Isometry3d relativeError(const Trajectory& gt, const Trajectory& est, std::size_t i,
                                std::size_t j) {
  const Eigen::Isometry3d d_gt = gt[i].T_world_ego.inverse() * gt[j].T_world_ego;
  const Eigen::Isometry3d d_est = est[i].T_world_ego.inverse() * est[j].T_world_ego;
  return d_gt.inverse() * d_est;
}

}  // namespace

AteResult absoluteTrajectoryError(const Trajectory& gt, const Trajectory& est,
                                  const Eigen::Isometry3d& T_gt_est) {
  check(gt, est);
  AteResult r;
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const double e =
        (gt[i].T_world_ego.translation() - T_gt_est * est[i].T_world_ego.translation()).norm();
    sum += e;
    sum_sq += e * e;
    r.max_m = std::max(r.max_m, e);
  }
  r.num_poses = static_cast<int>(gt.size());
  r.mean_m = sum / r.num_poses;
  r.rmse_m = std::sqrt(sum_sq / r.num_poses);
  return r;
}

Eigen::Isometry3d alignUmeyamaSE3(const Trajectory& gt, const Trajectory& est) {
  check(gt, est);
  const auto n = static_cast<Eigen::Index>(gt.size());
  if (n < 3) {  // too few points to fix a rotation: align the first poses instead
    return Eigen::Isometry3d(gt[0].T_world_ego * est[0].T_world_ego.inverse());
  }
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    src.col(i) = est[i].T_world_ego.translation();
    dst.col(i) = gt[i].T_world_ego.translation();
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = Eigen::umeyama(src, dst, false);
  return T;
}

TrajectoryErrorResult evaluateTrajectory(const Trajectory& gt, const Trajectory& est,
                                         const TrajectoryErrorConfig& cfg) {
  check(gt, est);
  TrajectoryErrorResult r;
  // Known start: the estimate begins where the ground truth begins.
  const Eigen::Isometry3d T_start = gt[0].T_world_ego * est[0].T_world_ego.inverse();
  r.ate = absoluteTrajectoryError(gt, est, T_start);
  r.ate_aligned = absoluteTrajectoryError(gt, est, alignUmeyamaSE3(gt, est));

  const auto delta = static_cast<std::size_t>(std::max(1, cfg.rpe_delta_frames));
  double t_sq = 0.0, r_sq = 0.0, t_sum = 0.0, r_sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i + delta < gt.size(); ++i) {
    const Eigen::Isometry3d e = relativeError(gt, est, i, i + delta);
    const double te = e.translation().norm();
    const double re = rotationAngle(e) * kRadToDeg;
    t_sq += te * te;
    r_sq += re * re;
    t_sum += te;
    r_sum += re;
    ++n;
  }
  if (n > 0) {
    r.rpe_trans_rmse_m = std::sqrt(t_sq / n);
    r.rpe_rot_rmse_deg = std::sqrt(r_sq / n);
    r.rpe_trans_mean_m = t_sum / n;
    r.rpe_rot_mean_deg = r_sum / n;
  }

  // KITTI odometry devkit: for every start frame (step 10) and length, the first frame beyond
  // that far along the path; errors divided by the length.
  const std::vector<double> dist = pathLengths(gt);
  double t_err = 0.0, r_err = 0.0;
  const auto step = static_cast<std::size_t>(std::max(1, cfg.segment_step_frames));
  for (std::size_t first = 0; first < gt.size(); first += step)
    for (double len : cfg.segment_lengths_m) {
      const auto it = std::upper_bound(dist.begin() + static_cast<std::ptrdiff_t>(first),
                                       dist.end(), dist[first] + len);
      if (it == dist.end()) continue;
      const auto last = static_cast<std::size_t>(it - dist.begin());
      const Eigen::Isometry3d e = relativeError(gt, est, first, last);
      t_err += e.translation().norm() / len;
      r_err += rotationAngle(e) / len;
      ++r.num_segments;
    }
  if (r.num_segments > 0) {
    r.kitti_trans_pct = 100.0 * t_err / r.num_segments;
    r.kitti_rot_deg_per_100m = 100.0 * kRadToDeg * r_err / r.num_segments;
  }
  return r;
}

}  // namespace slammot::eval
