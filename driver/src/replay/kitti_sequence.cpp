#include "driver/replay/kitti_sequence.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/oxts.hpp"
#include "eval/kitti/point_times.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/seqmap_check.hpp"
#include "eval/kitti/tracking_file.hpp"

namespace slammot::driver {

namespace fs = std::filesystem;

namespace {

void requireDir(const fs::path& dir, const std::string& what) {
  if (!fs::is_directory(dir)) throw std::runtime_error(what + " folder not found: " + dir.string());
}

int lastLabelFrame(const fs::path& labels, const std::string& seq) {
  const fs::path file = labels / (seq + ".txt");
  if (!fs::exists(file)) return -1;
  int last = -1;
  for (const auto& row : eval::readKittiTrackingFile(file, eval::KittiTrackingKind::kLabels))
    last = std::max(last, row.frame);
  return last;
}

std::string frameFile(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.bin", frame);
  return name;
}

eval::DetectionsPerFrame readDetections(const KittiInputPaths& paths, const SequenceSpec& spec,
                                        const eval::KittiCalib& calib,
                                        const eval::ScoreCalibration& calibration) {
  requireDir(paths.detections, "detections");
  eval::DetectionReadOptions options;
  options.score_calibration = calibration;
  options.num_frames = spec.num_frames;
  if (eval::detectDetectionLayout(paths.detections, spec.name) != eval::DetectionLayout::kAb3dmot)
    return eval::readKittiObjectDetections(paths.detections, spec.name, calib, options);
  std::vector<ObjectClass> classes;
  for (const ObjectClass cls : {ObjectClass::kCar, ObjectClass::kPedestrian, ObjectClass::kCyclist})
    if (fs::is_directory(paths.detections / eval::ab3dmotClassFolder(cls))) classes.push_back(cls);
  return eval::readAb3dmotDetections(paths.detections, spec.name, calib, options, classes);
}

/// The ego poses of the pose file, else of oxts/<seq>.txt, else none; sets in.ego_source.
void readEgoPoses(const KittiInputPaths& paths, KittiSequenceInput& in) {
  const SequenceSpec& spec = in.spec;
  std::vector<Eigen::Isometry3d> poses;
  if (paths.poses_dir) {
    const fs::path file = *paths.poses_dir / (spec.name + ".txt");
    if (!fs::exists(file)) throw std::runtime_error("pose file not found: " + file.string());
    poses = eval::readKittiPoses(file);
    if (paths.poses_frame == PoseFileFrame::kCamera) {
      poses = eval::posesOfMountedSensor(poses, rectFromVelo(in.calib));
      in.ego_source = "poses (camera frame) " + file.string();
    } else {
      in.ego_source = "poses (LiDAR frame) " + file.string();
    }
  } else if (fs::exists(paths.root / "oxts" / (spec.name + ".txt"))) {
    poses = oxtsToLidarPoses(eval::readOxts(paths.root / "oxts" / (spec.name + ".txt")), in.calib);
    in.ego_source = "oxts";
  } else {
    in.ego_source = "none (sensor frame)";
  }
  if (poses.empty()) return;
  if (static_cast<int>(poses.size()) < spec.num_frames) {
    throw std::runtime_error("sequence " + spec.name + ": " + std::to_string(poses.size()) +
                             " ego poses (" + in.ego_source + ") for " +
                             std::to_string(spec.num_frames) + " frames");
  }
  poses.resize(static_cast<std::size_t>(spec.num_frames));
  in.T_world_ego = std::move(poses);
}

/// Every frame's velodyne scan (or none when one is missing) and their point times.
void findScans(const KittiInputPaths& paths, KittiSequenceInput& in) {
  const SequenceSpec& spec = in.spec;
  const fs::path velo = paths.root / "velodyne" / spec.name;
  if (fs::is_directory(velo)) {
    std::vector<fs::path> scans;
    for (int f = 0; f < spec.num_frames; ++f) {
      const fs::path scan = velo / frameFile(f);
      if (fs::exists(scan)) {
        ++in.scans_found;
        scans.push_back(scan);
      }
    }
    if (in.scans_found == spec.num_frames) in.scans = std::move(scans);
  }
  const fs::path times = eval::pointTimesDir(paths.root, spec.name);
  if (in.scans.empty() || !fs::is_directory(times)) return;
  for (int f = 0; f < spec.num_frames; ++f) {
    const fs::path file = times / frameFile(f);
    if (!fs::exists(file))  // half a set would deskew some frames only: refuse it
      throw std::runtime_error("point times missing: " + file.string() + " (" + times.string() +
                               " must hold one for every scan)");
    in.point_times.push_back(file);
  }
}

}  // namespace

std::vector<SequenceSpec> listKittiSequences(const KittiInputPaths& paths) {
  requireDir(paths.root, "KITTI root");
  const fs::path labels = paths.root / "label_02";
  std::vector<SequenceSpec> specs;
  if (paths.seqmap) {
    if (!fs::exists(*paths.seqmap))
      throw std::runtime_error("seqmap not found: " + paths.seqmap->string());
    const auto entries = eval::readSeqmap(*paths.seqmap, eval::SeqmapLayout::kLastFrameIndex);
    std::vector<int> last_gt;
    for (const auto& e : entries) last_gt.push_back(lastLabelFrame(labels, e.sequence));
    const bool have_labels =
        std::all_of(last_gt.begin(), last_gt.end(), [](int f) { return f >= 0; });
    const eval::SeqmapLayout layout = have_labels ? eval::guessSeqmapLayout(entries, last_gt)
                                                  : eval::SeqmapLayout::kLastFrameIndex;
    const auto resolved = eval::readSeqmap(*paths.seqmap, layout);
    eval::checkSeqmapAgainstLabels(resolved, last_gt, paths.seqmap->string(),
                                   paths.allow_seqmap_mismatch);
    for (const auto& e : resolved) specs.push_back({e.sequence, e.last_frame + 1});
  } else {
    requireDir(labels, "label_02 (or pass --seqmap)");
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(labels))
      if (e.is_regular_file() && e.path().extension() == ".txt") names.push_back(e.path().stem());
    std::sort(names.begin(), names.end());
    for (const auto& n : names) specs.push_back({n, lastLabelFrame(labels, n) + 1});
  }
  if (specs.empty())
    throw std::runtime_error("no sequences to replay under " + paths.root.string());
  return specs;
}

KittiSequenceInput loadKittiSequence(const KittiInputPaths& paths, const SequenceSpec& spec,
                                     const eval::ScoreCalibration& calibration) {
  KittiSequenceInput in;
  in.spec = spec;
  const fs::path calib_file = paths.root / "calib" / (spec.name + ".txt");
  if (!fs::exists(calib_file))
    throw std::runtime_error("calibration not found: " + calib_file.string());
  in.calib = eval::readKittiCalib(calib_file);
  in.detections = readDetections(paths, spec, in.calib, calibration);
  readEgoPoses(paths, in);
  findScans(paths, in);
  return in;
}

}  // namespace slammot::driver
