#pragma once
// In-memory rows of the KITTI tracking formats, shared by the readers/writers and the evaluator.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace slammot::eval {

/// One line of a KITTI tracking label (17 columns) or result file (18: + score).
struct KittiTrackingRow {
  int frame = 0;
  int track_id = -1;  ///< -1 for DontCare.
  std::string type;   ///< "Car", "Van", "Pedestrian", "DontCare", ... as written.
  int truncated = 0;  ///< Tracking benchmark: integer 0/1/2.
  int occluded = 0;   ///< 0 visible, 1 partly, 2 largely, 3 unknown.
  double alpha = -10.0;
  Eigen::Vector4d bbox_2d = Eigen::Vector4d::Zero();  ///< left, top, right, bottom (pixels).
  double h = -1.0, w = -1.0, l = -1.0;                ///< Metres.
  Eigen::Vector3d location = Eigen::Vector3d::Constant(-1000.0);  ///< Bottom centre, rect. camera.
  double rotation_y = -10.0;
  double score = 1.0;  ///< Results only.
  bool has_score = false;
};

/// A whole sequence of rows, in file order.
using KittiTrackingSequence = std::vector<KittiTrackingRow>;

/// KITTI tracking calibration of one sequence (either spelling in the file).
struct KittiCalib {
  Eigen::Matrix<double, 3, 4> P2 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix3d R_rect = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 4> Tr_velo_cam = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix<double, 3, 4> Tr_imu_velo = Eigen::Matrix<double, 3, 4>::Zero();
};

/// One entry of a seqmap file: sequence name and its frame range [first, last].
struct SeqmapEntry {
  std::string sequence;  ///< "0001"
  int first_frame = 0;
  int last_frame = 0;  ///< Inclusive.
};

}  // namespace slammot::eval
