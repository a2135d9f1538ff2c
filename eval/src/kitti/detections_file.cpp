#include "eval/kitti/detections_file.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/parse_error.hpp"
#include "eval/run_paths.hpp"
#include "text_table.hpp"

namespace slammot::eval {

namespace {

// A frame number past the plausibility bound is a corrupt file, not a long drive; the bound also
// limits the memory a file can claim.
const int kMaxFramesWithoutCount =
    static_cast<int>(plausibility::rule(plausibility::Quantity::kFrame).hi);

constexpr ObjectClass kAb3dmotClasses[] = {ObjectClass::kCar, ObjectClass::kPedestrian,
                                           ObjectClass::kCyclist};

int ab3dmotTypeCode(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kPedestrian: return 1;
    case ObjectClass::kCar: return 2;
    case ObjectClass::kCyclist: return 3;
    default: return 0;
  }
}

using plausibility::Quantity;

/// Shared tail of both layouts: camera box fields -> LiDAR detection, calibrated score. Every
/// field must pass the shared plausibility table (absurd sizes or positions corrupt the scores).
Detection makeDetection(const kitti_detail::TextTable& t, ObjectClass cls, std::size_t score_col,
                        std::size_t h_col, const Eigen::Affine3d& T_rect_velo,
                        const DetectionReadOptions& options) {
  KittiCameraBox cam;
  cam.h_m = t.plausible(h_col, Quantity::kBoxSize, "box size h");
  cam.w_m = t.plausible(h_col + 1, Quantity::kBoxSize, "box size w");
  cam.l_m = t.plausible(h_col + 2, Quantity::kBoxSize, "box size l");
  cam.bottom_center_rect_m = {t.plausible(h_col + 3, Quantity::kPosition, "x"),
                              t.plausible(h_col + 4, Quantity::kPosition, "y"),
                              t.plausible(h_col + 5, Quantity::kPosition, "z")};
  cam.rotation_y_rad = t.plausible(h_col + 6, Quantity::kAngle, "rotation_y");
  Detection det;
  det.box_sensor = kittiCameraToLidar(cam, T_rect_velo);
  det.cls = cls;
  det.raw_score = t.plausible(score_col, Quantity::kScore, "score");
  const auto c = options.score_calibration.apply(det.raw_score);
  if (!c) {
    t.failAt(score_col, "score " + std::string(t.token(score_col).text) +
                            " is outside [0, 1] for " + "score calibration '" +
                            toString(options.score_calibration) +
                            "' (choose sigmoid or linear for this detector)");
  }
  det.confidence = *c;
  return det;
}

/// The 2D box (recomputed on output) and alpha are only validated.
void checkImageFields(const kitti_detail::TextTable& t, std::size_t box_col,
                      std::size_t alpha_col) {
  static const char* const kNames[4] = {"bbox_left", "bbox_top", "bbox_right", "bbox_bottom"};
  for (std::size_t k = 0; k < 4; ++k)
    t.plausible(box_col + k, Quantity::kImageCoordinate, kNames[k]);
  t.plausible(alpha_col, Quantity::kAngle, "alpha");
}

void place(const kitti_detail::TextTable& t, std::size_t frame_col, int frame,
           const DetectionReadOptions& options, Detection det, DetectionsPerFrame& out) {
  if (frame < 0) t.failAt(frame_col, "negative frame " + std::to_string(frame));
  if (options.num_frames > 0 && frame >= options.num_frames) {
    t.failAt(frame_col, "frame " + std::to_string(frame) + " beyond the sequence's " +
                            std::to_string(options.num_frames) + " frames");
  }
  t.checkPlausible(frame_col, Quantity::kFrame, "frame", frame);
  if (static_cast<std::size_t>(frame) >= out.size())
    out.resize(static_cast<std::size_t>(frame) + 1);
  out[static_cast<std::size_t>(frame)].push_back(det);
}

void padFrames(const DetectionReadOptions& options, DetectionsPerFrame& out) {
  if (options.num_frames > 0) out.resize(static_cast<std::size_t>(options.num_frames));
}

}  // namespace

std::string ab3dmotClassFolder(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kCar: return "Car";
    case ObjectClass::kPedestrian: return "Pedestrian";
    case ObjectClass::kCyclist: return "Cyclist";
    default:
      throw std::invalid_argument("no AB3DMOT folder for class " + std::string(toString(cls)));
  }
}

void parseAb3dmotDetections(std::string_view text, const std::string& source,
                            ObjectClass file_class, const Eigen::Affine3d& T_rect_velo,
                            const DetectionReadOptions& options, DetectionsPerFrame& out) {
  kitti_detail::TextTable t(text, source, ',');
  while (t.next()) {
    t.expectColumns(15, "AB3DMOT detection");
    const int frame = t.integer(0);
    const int type = t.integer(1);
    if (type != ab3dmotTypeCode(file_class)) {
      t.failAt(1, "type " + std::to_string(type) + " in a " + ab3dmotClassFolder(file_class) +
                      " file (1 Pedestrian, 2 Car, 3 Cyclist)");
    }
    checkImageFields(t, 2, 14);
    place(t, 0, frame, options, makeDetection(t, file_class, 6, 7, T_rect_velo, options), out);
  }
}

void parseKittiObjectDetections(std::string_view text, const std::string& source, int frame,
                                const Eigen::Affine3d& T_rect_velo,
                                const DetectionReadOptions& options, DetectionsPerFrame& out) {
  kitti_detail::TextTable t(text, source);
  while (t.next()) {
    t.expectColumns(16, "KITTI object result");
    const std::string type(t.token(0).text);
    if (type == "DontCare") continue;
    const auto cls = parseObjectClass(type);
    if (!cls) t.failAt(0, "unknown object type '" + type + "'");
    for (std::size_t k = 1; k < 3; ++k) t.number(k);  // truncated, occluded: not used
    checkImageFields(t, 4, 3);
    place(t, 0, frame, options, makeDetection(t, *cls, 15, 8, T_rect_velo, options), out);
  }
}

DetectionLayout detectDetectionLayout(const std::filesystem::path& det_dir,
                                      const std::string& seq) {
  for (const ObjectClass cls : kAb3dmotClasses) {
    if (std::filesystem::exists(det_dir / ab3dmotClassFolder(cls) / (seq + ".txt")))
      return DetectionLayout::kAb3dmot;
  }
  if (std::filesystem::is_directory(det_dir / seq)) return DetectionLayout::kKittiObject;
  throw std::runtime_error("no detections for sequence " + seq + " in " + det_dir.string() +
                           " (looked for {Car,Pedestrian,Cyclist}/" + seq + ".txt and " + seq +
                           "/)");
}

DetectionsPerFrame readAb3dmotDetections(const std::filesystem::path& det_dir,
                                         const std::string& seq, const KittiCalib& calib,
                                         const DetectionReadOptions& options,
                                         const std::vector<ObjectClass>& classes) {
  const Eigen::Affine3d T_rect_velo = rectFromVelo(calib);
  DetectionsPerFrame out;
  for (const ObjectClass cls : classes) {
    const auto path = det_dir / ab3dmotClassFolder(cls) / (seq + ".txt");
    parseAb3dmotDetections(kitti_detail::readFileBytes(path), path.string(), cls, T_rect_velo,
                           options, out);
  }
  padFrames(options, out);
  return out;
}

DetectionsPerFrame readKittiObjectDetections(const std::filesystem::path& det_dir,
                                             const std::string& seq, const KittiCalib& calib,
                                             const DetectionReadOptions& options) {
  const Eigen::Affine3d T_rect_velo = rectFromVelo(calib);
  const auto dir = det_dir / seq;
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("no folder " + dir.string());
  std::vector<std::pair<int, std::filesystem::path>> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    const std::string stem = entry.path().stem().string();
    int frame = -1;
    const auto r = std::from_chars(stem.data(), stem.data() + stem.size(), frame);
    if (r.ec != std::errc() || r.ptr != stem.data() + stem.size() || frame < 0 ||
        (options.num_frames <= 0 && frame >= kMaxFramesWithoutCount))
      throw std::runtime_error(entry.path().string() + ": file name is not a frame number");
    files.emplace_back(frame, entry.path());
  }
  std::sort(files.begin(), files.end());
  DetectionsPerFrame out;
  for (const auto& [frame, path] : files) {
    if (options.num_frames > 0 && frame >= options.num_frames)
      throw std::runtime_error(path.string() + ": frame beyond the sequence's " +
                               std::to_string(options.num_frames) + " frames");
    if (static_cast<std::size_t>(frame) >= out.size())
      out.resize(static_cast<std::size_t>(frame) + 1);
    parseKittiObjectDetections(kitti_detail::readFileBytes(path), path.string(), frame, T_rect_velo,
                               options, out);
  }
  padFrames(options, out);
  return out;
}

std::string formatAb3dmotDetections(const DetectionsPerFrame& detections, ObjectClass cls,
                                    const KittiCalib& calib, const DetectionWriteOptions& options) {
  const int code = ab3dmotTypeCode(cls);
  if (code == 0)
    throw std::invalid_argument("AB3DMOT layout has no class " + std::string(toString(cls)));
  const Eigen::Affine3d T_rect_velo = rectFromVelo(calib);
  std::string out;
  char buf[512];
  for (std::size_t f = 0; f < detections.size(); ++f) {
    for (const Detection& det : detections[f]) {
      if (kittiEvalClass(det.cls) != cls) continue;
      const KittiCameraBox cam = kittiLidarToCamera(det.box_sensor, T_rect_velo);
      const auto box2d = projectBoxToImage(cam, calib.P2, options.image);
      if (!box2d && options.skip_outside_image) continue;
      const Eigen::Vector4d b = box2d.value_or(Eigen::Vector4d::Zero());
      std::snprintf(buf, sizeof(buf),
                    "%zu,%d,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", f,
                    code, b[0], b[1], b[2], b[3], det.raw_score, cam.h_m, cam.w_m, cam.l_m,
                    cam.bottom_center_rect_m.x(), cam.bottom_center_rect_m.y(),
                    cam.bottom_center_rect_m.z(), cam.rotation_y_rad, observationAlpha(cam));
      out += buf;
    }
  }
  return out;
}

void writeAb3dmotDetections(const std::filesystem::path& det_dir, const std::string& seq,
                            const DetectionsPerFrame& detections, const KittiCalib& calib,
                            const DetectionWriteOptions& options) {
  for (const ObjectClass cls : kAb3dmotClasses) {
    writeFileAtomic(det_dir / ab3dmotClassFolder(cls) / (seq + ".txt"),
                    formatAb3dmotDetections(detections, cls, calib, options));
  }
}

}  // namespace slammot::eval
