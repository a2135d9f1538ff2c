#include "slammot/odometry/lidar_odometry.hpp"

#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "slammot/core/se3.hpp"
#include "slammot/odometry/deskew.hpp"
#include "slammot/odometry/scan_filter.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"

namespace slammot {
namespace {

// Range at which a rotation-rate change is turned into a displacement for the refinement test.
constexpr double kTypicalRange_m = 30.0;

OdometryStatus statusOf(IcpStatus s) {
  switch (s) {
    case IcpStatus::kConverged: return OdometryStatus::kOk;
    case IcpStatus::kMaxIterations: return OdometryStatus::kMaxIterations;
    case IcpStatus::kTooFewCorrespondences: return OdometryStatus::kTooFewCorrespondences;
    case IcpStatus::kNumericalFailure: return OdometryStatus::kNumericalFailure;
  }
  return OdometryStatus::kNumericalFailure;
}

}  // namespace

LidarOdometry::LidarOdometry(const OdometryConfig& config,
                             const Eigen::Isometry3d& T_world_ego_initial)
    : config_((validateOdometryConfig(config), config)),
      local_map_(config.voxel_size_m, config.max_points_per_voxel, config.min_map_point_spacing_m),
      output_map_(config.output_map_voxel_m),
      threshold_(config.initial_threshold_m, config.min_motion_m, config.max_range_m,
                 config.min_threshold_m),
      keyframes_(
          {config.keyframe_distance_m, config.keyframe_angle_rad, config.keyframe_max_interval_s}),
      T_world_prev_(isValidPose(T_world_ego_initial) ? T_world_ego_initial
                                                     : Eigen::Isometry3d::Identity()),
      T_world_first_(Eigen::Isometry3d::Identity()) {}

void LidarOdometry::selectStaticPoints(const PointCloud& scan, const std::vector<Box3>& boxes,
                                       OdometryResult* result) {
  selectValidPoints(scan, config_.min_range_m, config_.max_range_m, &valid_idx_);
  if (config_.remove_dynamic && !boxes.empty()) {
    kept_idx_ = valid_idx_;
    const int removed = removePointsInBoxes(
        scan.xyz_m, BoxSetFilter(boxes, config_.dynamic_box_margin_m), &kept_idx_);
    if (removed <= config_.dynamic_max_removed_fraction * static_cast<double>(valid_idx_.size())) {
      valid_idx_.swap(kept_idx_);
      result->points_dynamic = removed;
    } else {
      result->dynamic_removal_skipped = true;
    }
  }
  downsampler_.select(scan.xyz_m, valid_idx_, config_.frame_voxel_ratio * config_.voxel_size_m,
                      &frame_idx_);
}

void LidarOdometry::prepareSource(const PointCloud& scan, const Vector6d& twist_per_s) {
  const Vector6d twist = config_.deskew ? twist_per_s : Vector6d::Zero();
  deskew_twist_ = twist;
  deskewPoints(scan.xyz_m, frame_idx_, scan.time_offset_s, twist, config_.reference_time_offset_s,
               &frame_ego_);
  source_ego_ =
      downsampler_.downsample(frame_ego_, config_.source_voxel_ratio * config_.voxel_size_m);
}

void LidarOdometry::restartMapFromFirstScan(const Vector6d& twist_per_s) {
  std::vector<int> all(first_raw_.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<Eigen::Vector3f> first_world;
  deskewPoints(first_raw_, all, first_times_s_, twist_per_s, config_.reference_time_offset_s,
               &first_world, T_world_first_);
  const std::vector<Eigen::Vector3f> samples =
      downsampler_.downsample(first_world, config_.frame_voxel_ratio * config_.voxel_size_m);
  local_map_.clear();
  local_map_.addPoints(samples, !config_.point_to_plane);
  if (config_.point_to_plane) local_map_.addPlaneSamples(first_world);
  if (config_.build_output_map) {
    output_map_.clear();
    output_map_.add(samples);
  }
}

void LidarOdometry::insertIntoMaps(const PointCloud& scan, const Eigen::Isometry3d& T_world_ego,
                                   bool keyframe) {
  const Eigen::Matrix3f R = T_world_ego.linear().cast<float>();
  const Eigen::Vector3f t = T_world_ego.translation().cast<float>();
  world_buffer_.resize(frame_ego_.size());
  for (std::size_t k = 0; k < frame_ego_.size(); ++k) world_buffer_[k] = R * frame_ego_[k] + t;
  local_map_.addPoints(world_buffer_, !config_.point_to_plane);
  if (keyframe && config_.build_output_map) output_map_.add(world_buffer_);
  if (config_.point_to_plane) {
    // Static points at full density (every plane_sample_stride-th) sharpen the voxel planes.
    deskewPoints(scan.xyz_m, valid_idx_, scan.time_offset_s, deskew_twist_,
                 config_.reference_time_offset_s, &world_buffer_, T_world_ego,
                 config_.plane_sample_stride);
    local_map_.addPlaneSamples(world_buffer_);
  }
  local_map_.removeFarFrom(T_world_ego.translation(), config_.max_range_m);
}

Matrix6d LidarOdometry::stepCovariance(const Matrix6d& icp_covariance, bool registered) const {
  Vector6d floor_sigma;
  if (registered) {
    floor_sigma << Eigen::Vector3d::Constant(config_.covariance_floor_translation_m),
        Eigen::Vector3d::Constant(config_.covariance_floor_rotation_rad);
  } else {
    floor_sigma << Eigen::Vector3d::Constant(config_.prediction_sigma_translation_m),
        Eigen::Vector3d::Constant(config_.prediction_sigma_rotation_rad);
  }
  Matrix6d cov = floor_sigma.cwiseAbs2().asDiagonal();
  if (registered) cov += icp_covariance;
  return cov;
}

Matrix6d LidarOdometry::calibratedStepCovariance(const ScanStep& step) const {
  if (!step.registered) return stepCovariance(step.icp_covariance, false);
  Matrix6d cov = config_.calibrated_covariance_scale * step.icp_covariance;
  const double angle = rotationAngle(T_world_prev_.inverse() * step.T_world_ego);
  const double s = config_.calibrated_rotation_sigma_per_rad * (scans_ > 0 ? angle : 0.0);
  cov.diagonal().tail<3>().array() += s * s;
  return cov;
}

LidarOdometry::ScanStep LidarOdometry::predict(double stamp_s) const {
  // Constant-velocity prediction over the time since the last scan.
  ScanStep step;
  step.dt_s = scans_ > 0 ? stamp_s - prev_stamp_s_ : config_.sweep_period_s;
  if (!(step.dt_s > 0.0 && step.dt_s <= 1.0)) step.dt_s = config_.sweep_period_s;
  step.T_world_pred = scans_ > 0 ? T_world_prev_ * expSE3(twist_per_s_ * step.dt_s) : T_world_prev_;
  step.T_world_ego = step.T_world_pred;
  return step;
}

void LidarOdometry::selectAndDeskew(const PointCloud& scan, const std::vector<Box3>& boxes,
                                    OdometryResult* result) {
  if (scan.consistent()) {
    selectStaticPoints(scan, boxes, result);
  } else {
    valid_idx_.clear();
    frame_idx_.clear();
  }
  result->points_used = static_cast<int>(frame_idx_.size());
  if (!frame_idx_.empty()) prepareSource(scan, twist_per_s_);
}

void LidarOdometry::keepFirstScan(const PointCloud& scan, const Eigen::Isometry3d& T_world_pred) {
  first_raw_.clear();
  first_times_s_.clear();
  for (const int i : valid_idx_) {
    first_raw_.push_back(scan.xyz_m[static_cast<std::size_t>(i)]);
    if (scan.time_offset_s.size() == scan.size())
      first_times_s_.push_back(scan.time_offset_s[static_cast<std::size_t>(i)]);
  }
  T_world_first_ = T_world_pred;
}

IcpOptions LidarOdometry::icpOptions(double sigma, double max_correspondence_m) const {
  IcpOptions options;
  options.max_iterations = config_.max_iterations;
  options.point_to_plane = config_.point_to_plane;
  options.convergence_tolerance = config_.convergence_tolerance;
  options.min_correspondences = config_.min_correspondences;
  options.max_correspondence_m = max_correspondence_m;
  options.kernel_m = std::max(config_.kernel_ratio * sigma, config_.min_kernel_m);
  options.fine_kernel_m = config_.fine_kernel_m;
  options.fine_max_correspondence_m = config_.fine_threshold_m;
  // The prior needs a velocity measured between two registered scans.
  options.motion_prior_weight = twist_measured_ ? config_.motion_prior_weight : 0.0;
  options.motion_prior_lever_m = config_.motion_prior_lever_m;
  return options;
}

void LidarOdometry::refineWithDeskew(const PointCloud& scan, const ScanStep& step,
                                     const IcpOptions& options, IcpResult* icp,
                                     OdometryResult* result) {
  const bool timed = config_.deskew && scan.time_offset_s.size() == scan.size();
  // Refinement passes start at the estimate, so only the narrow stage runs.
  IcpOptions fine = options;
  if (config_.fine_kernel_m > 0.0) {
    fine.kernel_m = std::min(options.kernel_m, config_.fine_kernel_m);
    fine.max_correspondence_m = std::min(options.max_correspondence_m, config_.fine_threshold_m);
  }
  for (int pass = 0; pass < config_.deskew_refinements && timed && icp->registered(); ++pass) {
    // Re-deskew with the velocity this registration implies, then refine from its estimate,
    // unless the velocity barely changed (the sweep would move by under the set distance).
    const Vector6d twist = logSE3(T_world_prev_.inverse() * icp->T_world_ego) / step.dt_s;
    const Vector6d change = twist - deskew_twist_;
    const double smear_m = config_.sweep_period_s *
                           (change.head<3>().norm() + kTypicalRange_m * change.tail<3>().norm());
    const bool restart = scans_ == 1 && !first_times_s_.empty();
    if (!restart && smear_m < config_.deskew_refine_min_change_m) break;
    if (restart) restartMapFromFirstScan(twist);
    prepareSource(scan, twist);
    *icp = alignScanToMap(source_ego_, local_map_, icp->T_world_ego, fine, &step.T_world_pred);
    result->iterations += icp->iterations;
  }
}

void LidarOdometry::registerAndRefine(const PointCloud& scan, ScanStep& step,
                                      OdometryResult* result) {
  const double sigma = threshold_.sigma();
  result->threshold_m = config_.threshold_ratio * sigma;
  if (frame_idx_.empty()) {
    result->status = OdometryStatus::kEmptyScan;
  } else if (local_map_.empty()) {
    // First scan (or the map was lost): it defines the map at the predicted pose.
    result->status = OdometryStatus::kFirstScan;
    step.update_map = true;
    step.registered = true;
    if (scans_ == 0) keepFirstScan(scan, step.T_world_pred);
  } else {
    const IcpOptions options = icpOptions(sigma, result->threshold_m);
    IcpResult icp = alignScanToMap(source_ego_, local_map_, step.T_world_pred, options);
    result->iterations = icp.iterations;
    refineWithDeskew(scan, step, options, &icp, result);
    result->inliers = icp.inliers;
    result->status = statusOf(icp.status);
    step.registered = icp.registered();
    step.update_map = step.registered;
    if (step.registered) {
      step.T_world_ego = icp.T_world_ego;
      step.icp_covariance = icp.covariance_ego;
      threshold_.update(step.T_world_pred.inverse() * step.T_world_ego,
                        (T_world_prev_.inverse() * step.T_world_ego).translation().norm());
    }
  }
  result->converged =
      result->status == OdometryStatus::kOk || result->status == OdometryStatus::kFirstScan;
  result->T_world_ego = step.T_world_ego;
}

void LidarOdometry::commit(const PointCloud& scan, double stamp_s, const ScanStep& step,
                           OdometryResult* result) {
  const Eigen::Isometry3d& T = step.T_world_ego;
  const bool registered = step.registered;
  keyframes_.addFrame(T, stepCovariance(step.icp_covariance, registered),
                      calibratedStepCovariance(step), stamp_s, registered, result);
  result->registration_covariance = registered ? step.icp_covariance : Matrix6d::Zero();
  if (step.update_map) insertIntoMaps(scan, T, result->is_keyframe);
  if (scans_ > 0 && registered) twist_per_s_ = logSE3(T_world_prev_.inverse() * T) / step.dt_s;
  twist_measured_ =
      scans_ > 0 && registered && prev_registered_ && result->status != OdometryStatus::kFirstScan;
  prev_registered_ = registered;
  if (!twist_per_s_.allFinite()) twist_per_s_.setZero();
  if (scans_ >= 1) {
    first_raw_.clear();
    first_times_s_.clear();
  }
  T_world_prev_ = T;
  prev_stamp_s_ = stamp_s;
  ++scans_;
}

OdometryResult LidarOdometry::registerScan(const PointCloud& scan, double stamp_s,
                                           const std::vector<Box3>& dynamic_boxes_sensor) {
  const auto t0 = std::chrono::steady_clock::now();
  OdometryResult result;
  result.stamp_s = stamp_s;
  result.points_in = static_cast<int>(scan.size());
  ScanStep step = predict(stamp_s);
  selectAndDeskew(scan, dynamic_boxes_sensor, &result);
  registerAndRefine(scan, step, &result);
  commit(scan, stamp_s, step, &result);
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace slammot
