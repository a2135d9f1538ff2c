#pragma once
// KITTI tracking result files from tracker outputs (docs/frames-and-conventions.md): 18 columns,
// rectified camera frame, a real 2D box (corners projected with P2, clipped), a per-track score.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "eval/kitti/image_projection.hpp"
#include "eval/kitti/kitti_types.hpp"
#include "slammot/core/trajectory.hpp"

namespace slammot::eval {

struct ResultWriterOptions {
  ImageSize image;            ///< Image the 2D boxes are clipped to (KITTI image_02: 1242x375).
  double near_plane_m = 0.1;  ///< Boxes are cut at this depth before projection.
  /// Every row of a track carries the track's mean score (useTrackMeanScores): the devkit ranks
  /// whole tracks by that mean anyway, and only an exactly representable one survives its
  /// re-averaging (docs/metrics.md, "Scores in result files"). false: each frame's own score.
  bool track_mean_score = true;
};

/// KITTI type written for a class: "Car", "Van", "Truck", "Pedestrian", "Cyclist"; bus -> "Tram",
/// motorcycle/bicycle -> "Cyclist", unknown -> "Misc".
std::string kittiResultType(ObjectClass cls);

/// Result rows of one sequence; tracks_per_frame[f] are frame f's outputs. Their box_world is in
/// the world of T_world_ego[f] (the frame's ego pose); with T_world_ego empty the boxes are taken
/// to be in the sensor (LiDAR) frame already. Tracks wholly behind the camera or outside the image
/// give no row. Throws std::invalid_argument when T_world_ego is neither empty nor one per frame,
/// or a track id is negative.
KittiTrackingSequence tracksToKittiRows(
    const std::vector<std::vector<TrackOutput>>& tracks_per_frame,
    const std::vector<Eigen::Isometry3d>& T_world_ego, const KittiCalib& calib,
    const ResultWriterOptions& options = {});

/// Grid of the written track scores: a multiple of 1/64 prints exactly with %.6f, and any sum of
/// up to millions of them is exact in a double, so the devkit's mean of a track is its score.
inline constexpr double kTrackScoreQuantum = 1.0 / 64.0;

/// Sets every row's score to the mean score of its track id over `rows`, rounded to the nearest
/// multiple of kTrackScoreQuantum.
void useTrackMeanScores(KittiTrackingSequence& rows);

/// One 18-column line per row (KITTI precision: %.6f).
std::string formatKittiResultRows(const KittiTrackingSequence& rows);
/// Writes `<dir>/<seq>.txt` atomically (an empty file when rows is empty).
void writeKittiResultFile(const std::filesystem::path& dir, const std::string& seq,
                          const KittiTrackingSequence& rows);

}  // namespace slammot::eval
