#pragma once
// The KITTI tracking protocol on top of the generic metrics: which rows count for a class, the
// ignore rules (DontCare regions, neighbouring classes, truncation/occlusion, 2D height), and the
// camera-frame boxes the 3D similarity is computed on.

#include <optional>
#include <string>
#include <string_view>

#include "eval/kitti/kitti_types.hpp"
#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/mot_sequence.hpp"

namespace slammot::eval {

enum class KittiClass { kCar, kPedestrian, kCyclist };

std::string_view toString(KittiClass cls);  ///< "car", "pedestrian", "cyclist"
std::optional<KittiClass> parseKittiClass(std::string_view name);

struct KittiProtocolConfig {
  KittiClass cls = KittiClass::kCar;
  /// kKittiDevkit: neighbour-class tracker boxes are loaded as ignorable (devkit); kTrackEval:
  /// only the class's own tracker boxes are loaded (TrackEval's KITTI preprocessing).
  ClearMotProtocol protocol = ClearMotProtocol::kKittiDevkit;
  int max_truncation = 0;         ///< GT with a larger truncation level is ignored.
  int max_occlusion = 2;          ///< GT with a larger occlusion level is ignored.
  bool min_height_filter = true;  ///< Unmatched tracker boxes <= min_height_px tall are dropped.
  double min_height_px = 25.0;
  double dontcare_min_overlap = 0.5;  ///< Unmatched tracker box dropped when this much of it
                                      ///< (intersection / its 2D area) lies in a DontCare box.
  SimilarityConfig similarity;        ///< 3D IoU by default.
};

/// The label box in camera axes re-ordered to (x_cam, z_cam, -y_cam): a right-handed, z-up frame,
/// so the core's IoU applies without calibration; yaw = -rotation_y, centre lifted by h/2.
Box3 kittiRowToCameraBox(const KittiTrackingRow& row);

/// Builds frames 0 .. num_frames-1 (extended when rows lie beyond) of one sequence for one class,
/// with similarities computed.
MotSequence buildKittiSequence(const std::string& name, const KittiTrackingSequence& gt_rows,
                               const KittiTrackingSequence& result_rows, int num_frames,
                               const KittiProtocolConfig& config);

}  // namespace slammot::eval
