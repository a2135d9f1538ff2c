#pragma once
// LiDAR odometry and mapping (paper Sec. III-B; docs/method.md): per scan, filter and downsample,
// drop points inside dynamic boxes, deskew with the constant-velocity motion, register to the
// local voxel-hash map from the constant-velocity prediction, update the map, pick keyframes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "slammot/core/box3.hpp"
#include "slammot/core/point_cloud.hpp"
#include "slammot/core/se3.hpp"
#include "slammot/odometry/adaptive_threshold.hpp"
#include "slammot/odometry/keyframe_tracker.hpp"
#include "slammot/odometry/odometry_config.hpp"
#include "slammot/odometry/odometry_result.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"
#include "slammot/odometry/static_map.hpp"
#include "slammot/odometry/voxel_downsample.hpp"
#include "slammot/odometry/voxel_hash_map.hpp"

namespace slammot {

class LidarOdometry {
 public:
  /// `T_world_ego_initial`: the pose given to the first scan (e.g. a known start).
  explicit LidarOdometry(
      const OdometryConfig& config = {},
      const Eigen::Isometry3d& T_world_ego_initial = Eigen::Isometry3d::Identity());

  /// Registers one sweep. `scan` is in the sensor frame, each point at its firing time
  /// (time_offset_s from the sweep start; no times = already compensated). `stamp_s` is the sweep
  /// start. `dynamic_boxes_sensor` (sensor frame, e.g. this scan's detections) are ignored unless
  /// config.remove_dynamic. Never throws on bad data: degenerate scans give converged = false and
  /// the predicted pose.
  OdometryResult registerScan(const PointCloud& scan, double stamp_s,
                              const std::vector<Box3>& dynamic_boxes_sensor = {});

  /// The accumulated static map (keyframes' static points, world frame, config.output_map_voxel_m).
  const std::vector<Eigen::Vector3f>& mapPoints() const { return output_map_.points(); }
  /// The local registration map (world frame).
  std::vector<Eigen::Vector3f> localMapPoints() const { return local_map_.points(); }
  const OdometryConfig& config() const { return config_; }
  /// Pose of the last scan (the initial pose before any).
  const Eigen::Isometry3d& lastPose() const { return T_world_prev_; }
  int numKeyframes() const { return keyframes_.numKeyframes(); }

 private:
  /// One scan's registration state, from the prediction to the commit.
  struct ScanStep {
    double dt_s = 0.0;  ///< Since the last scan (the sweep period when implausible).
    Eigen::Isometry3d T_world_pred = Eigen::Isometry3d::Identity();  ///< Constant-velocity guess.
    Eigen::Isometry3d T_world_ego =
        Eigen::Isometry3d::Identity();  ///< Result; pred if unregistered.
    Matrix6d icp_covariance = Matrix6d::Zero();
    bool registered = false;
    bool update_map = false;
  };

  // registerScan's steps, in order.
  ScanStep predict(double stamp_s) const;
  void selectAndDeskew(const PointCloud& scan, const std::vector<Box3>& boxes,
                       OdometryResult* result);
  void registerAndRefine(const PointCloud& scan, ScanStep& step, OdometryResult* result);
  void commit(const PointCloud& scan, double stamp_s, const ScanStep& step, OdometryResult* result);

  void keepFirstScan(const PointCloud& scan, const Eigen::Isometry3d& T_world_pred);
  IcpOptions icpOptions(double sigma, double max_correspondence_m) const;
  void refineWithDeskew(const PointCloud& scan, const ScanStep& step, const IcpOptions& options,
                        IcpResult* icp, OdometryResult* result);
  void selectStaticPoints(const PointCloud& scan, const std::vector<Box3>& boxes,
                          OdometryResult* result);
  void prepareSource(const PointCloud& scan, const Vector6d& twist_per_s);
  void restartMapFromFirstScan(const Vector6d& twist_per_s);
  void insertIntoMaps(const PointCloud& scan, const Eigen::Isometry3d& T_world_ego, bool keyframe);
  Matrix6d stepCovariance(const Matrix6d& icp_covariance, bool registered) const;
  /// The step's covariance under OdometryConfig::calibrated_* (the prediction's when unregistered).
  Matrix6d calibratedStepCovariance(const ScanStep& step) const;

  OdometryConfig config_;
  VoxelHashMap local_map_;
  StaticMap output_map_;
  AdaptiveThreshold threshold_;
  KeyframeTracker keyframes_;
  VoxelDownsampler downsampler_;

  int scans_ = 0;                 // scans seen
  bool prev_registered_ = false;  // the last scan registered (or started the map)
  bool twist_measured_ = false;   // twist_per_s_ comes from two registered scans
  double prev_stamp_s_ = 0.0;
  Eigen::Isometry3d T_world_prev_;
  Vector6d twist_per_s_ = Vector6d::Zero();   // body twist of the last step
  Vector6d deskew_twist_ = Vector6d::Zero();  // twist the current scan was deskewed with

  // Per-scan buffers (kept to avoid allocations).
  std::vector<int> valid_idx_;
  std::vector<int> kept_idx_;  ///< valid_idx_ less the points in dynamic boxes (scratch).
  std::vector<int> frame_idx_;
  std::vector<Eigen::Vector3f> frame_ego_;
  std::vector<Eigen::Vector3f> source_ego_;
  std::vector<Eigen::Vector3f> world_buffer_;

  // The first scan, kept until the second one gives a velocity to deskew it with.
  std::vector<Eigen::Vector3f> first_raw_;
  std::vector<float> first_times_s_;
  Eigen::Isometry3d T_world_first_;
};

}  // namespace slammot
