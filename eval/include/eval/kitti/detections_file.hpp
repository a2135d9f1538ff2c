#pragma once
// Detector outputs on KITTI tracking sequences, read into per-frame LiDAR-frame detections.
//  - AB3DMOT layout: <det_dir>/<Class>/<seq>.txt, comma-separated, 15 columns:
//    frame, type (1 Pedestrian, 2 Car, 3 Cyclist), x1, y1, x2, y2, score, h, w, l, x, y, z, rot_y,
//    alpha (camera box: rectified camera frame, bottom centre).
//  - KITTI object-result layout: <det_dir>/<seq>/<frame:06d>.txt, space-separated, 16 columns:
//    type truncated occluded alpha x1 y1 x2 y2 h w l x y z rot_y score.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "eval/kitti/image_projection.hpp"
#include "eval/kitti/kitti_types.hpp"
#include "eval/kitti/score_calibration.hpp"
#include "slammot/core/detection.hpp"

namespace slammot::eval {

/// detections[frame] = that frame's detections, LiDAR frame, raw_score as in the file.
using DetectionsPerFrame = std::vector<std::vector<Detection>>;

struct DetectionReadOptions {
  ScoreCalibration score_calibration;  ///< raw score -> c_det; errors name the offending line.
  int num_frames = 0;  ///< > 0: result has exactly this many frames, a later frame is an error.
};

enum class DetectionLayout { kAb3dmot, kKittiObject };

/// AB3DMOT folder name of an evaluation class ("Car", "Pedestrian", "Cyclist").
std::string ab3dmotClassFolder(ObjectClass cls);

/// Appends the detections of one AB3DMOT class file's text to `out` (grown as frames appear).
/// An empty text is valid (no detections). A type not matching `file_class`, a negative frame,
/// a frame >= num_frames, a score the calibration rejects or a malformed line throws
/// KittiParseError.
void parseAb3dmotDetections(std::string_view text, const std::string& source,
                            ObjectClass file_class, const Eigen::Affine3d& T_rect_velo,
                            const DetectionReadOptions& options, DetectionsPerFrame& out);
/// Appends the detections of one KITTI object-result text (one frame) to out[frame].
void parseKittiObjectDetections(std::string_view text, const std::string& source, int frame,
                                const Eigen::Affine3d& T_rect_velo,
                                const DetectionReadOptions& options, DetectionsPerFrame& out);

/// Which layout <det_dir> holds for `seq` (an AB3DMOT class folder with <seq>.txt, or a <seq>/
/// folder); throws std::runtime_error naming what was looked for when neither exists.
DetectionLayout detectDetectionLayout(const std::filesystem::path& det_dir, const std::string& seq);
/// Reads the class files of `classes` (each must exist) and merges them per frame.
DetectionsPerFrame readAb3dmotDetections(const std::filesystem::path& det_dir,
                                         const std::string& seq, const KittiCalib& calib,
                                         const DetectionReadOptions& options,
                                         const std::vector<ObjectClass>& classes);
/// Reads every <det_dir>/<seq>/<frame>.txt (file stem = frame number); frames without a file have
/// no detections.
DetectionsPerFrame readKittiObjectDetections(const std::filesystem::path& det_dir,
                                             const std::string& seq, const KittiCalib& calib,
                                             const DetectionReadOptions& options);

struct DetectionWriteOptions {
  ImageSize image;                 ///< For the 2D box column.
  bool skip_outside_image = true;  ///< Drop boxes with no visible 2D box (as KITTI detectors do).
};
/// AB3DMOT-layout text of the detections whose KITTI evaluation class (kittiEvalClass) is `cls`;
/// the score column is raw_score, the 2D box the projected 3D box.
std::string formatAb3dmotDetections(const DetectionsPerFrame& detections, ObjectClass cls,
                                    const KittiCalib& calib,
                                    const DetectionWriteOptions& options = {});
/// Writes <det_dir>/{Car,Pedestrian,Cyclist}/<seq>.txt atomically, each even if empty.
void writeAb3dmotDetections(const std::filesystem::path& det_dir, const std::string& seq,
                            const DetectionsPerFrame& detections, const KittiCalib& calib,
                            const DetectionWriteOptions& options = {});

}  // namespace slammot::eval
