#include "driver/export/kitti_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "driver/run/eval_settings.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "eval/kitti/calib.hpp"
#include "eval/kitti/detections_file.hpp"
#include "eval/kitti/image_projection.hpp"
#include "eval/kitti/oxts_writer.hpp"
#include "eval/kitti/point_times.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/result_writer.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "eval/kitti/velodyne.hpp"
#include "eval/run_paths.hpp"
#include "sim/detector/detector_config.hpp"
#include "sim/detector/detector_emulator.hpp"
#include "sim/scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "slammot/core/conversions.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

std::string frameName(int frame) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", frame);
  return buf;
}

/// P0, P1, P3 lines ahead of the project's calib text: some third-party readers need all four.
std::string calibText(const eval::KittiCalib& calib) {
  std::string out;
  for (const char* key : {"P0:", "P1:"}) {
    Eigen::Matrix<double, 3, 4> P = calib.P2;
    P(0, 3) = key[1] == '0' ? 0.0 : -386.1448;  // P0 at the reference camera, P1 the right grey one
    P(1, 3) = 0.0;
    P(2, 3) = 0.0;
    out += key;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.12e", P(r, c));
        out += buf;
      }
    out += "\n";
  }
  std::string rest = eval::formatKittiCalib(calib);
  const std::size_t after_p2 = rest.find('\n') + 1;
  std::string p3 = rest.substr(0, after_p2);
  p3.replace(0, 3, "P3:");
  return out + rest.substr(0, after_p2) + p3 + rest.substr(after_p2);
}

/// The scenario's `detector:` block with --profile and --set detector.KEY=VALUE merged in, as
/// `slammot run` applies them (none: the scenario as is), parsed once.
sim::DetectorConfig exportDetector(const ExportOptions& options, const sim::ScenarioFile& file) {
  YamlBlock block = fileBlock(file.yaml, "detector");
  if (!options.profile.empty()) setYamlKey(block, "profile", options.profile, "--profile");
  for (const std::string& text : options.detector_sets) {
    const SetOverride s = parseSetOverride(text);
    if (s.block != "detector")
      throw std::invalid_argument("export: --set " + text +
                                  ": only detector.KEY=VALUE applies here");
    setYamlKey(block, s.path, s.value, "--set " + text);
  }
  return sim::detectorConfigFromNode(block.node, file.scenario.file.string());
}

// The pose files stay headerless (KITTI odometry readers take 12 numbers a line); their frame
// is stated beside them.
constexpr const char* kPosesFrameNote =
    "poses/<seq>.txt: KITTI odometry layout, row-major 3x4 [R|t] per frame, one line a frame.\n"
    "Frame: T_cam0_cami, the rectified camera 0 of frame i in camera 0 of frame 0 (x right,\n"
    "y down, z forward), as KITTI odometry ground truth and ORB-SLAM3 write them; the LiDAR\n"
    "poses are T_velo0_veloi = (R_rect Tr_velo_cam)^-1 T_cam0_cami (R_rect Tr_velo_cam) with the\n"
    "calib/<seq>.txt of the sequence (`slammot kitti --poses DIR --poses-frame camera`).\n"
    "oxts/<seq>.txt holds the same trajectory as GPS/IMU records (the devkit's convention).\n";

}  // namespace

eval::KittiCalib syntheticKittiCalib() {
  eval::KittiCalib c;
  c.P2 << 721.5377, 0.0, 609.5593, 44.85728, 0.0, 721.5377, 172.854, 0.2163791, 0.0, 0.0, 1.0,
      0.002745884;
  c.R_rect.setIdentity();
  c.Tr_velo_cam << 0, -1, 0, 0.0, 0, 0, -1, -0.08, 1, 0, 0, -0.27;
  c.Tr_imu_velo << 1, 0, 0, -0.81, 0, 1, 0, 0.32, 0, 0, 1, -0.80;
  return c;
}

// Labels and results spell classes the same way, but for the bus: KITTI has no bus class (its
// Tram is a rail vehicle), and its Truck class holds the long road vehicles a bus is, so a car
// detection on a bus is, as on a KITTI truck, neither a match nor a false positive.
std::string kittiTypeName(ObjectClass cls) {
  return cls == ObjectClass::kBus ? "Truck" : eval::kittiResultType(cls);
}

eval::KittiTrackingRow kittiLabelRow(const GroundTruthObject& o,
                                     const Eigen::Isometry3d& T_world_velo,
                                     const eval::KittiCalib& calib, int frame) {
  const Box3 box_velo = transformBox(T_world_velo.inverse(), o.box_world);
  const KittiCameraBox cam = kittiLidarToCamera(box_velo, eval::rectFromVelo(calib));
  eval::KittiTrackingRow row;
  row.frame = frame;
  row.track_id = o.id;
  row.type = kittiTypeName(o.cls);
  row.occluded = o.visible_fraction >= 0.8 ? 0 : o.visible_fraction >= 0.4 ? 1 : 2;
  row.alpha = eval::observationAlpha(cam);
  row.h = cam.h_m;
  row.w = cam.w_m;
  row.l = cam.l_m;
  row.location = cam.bottom_center_rect_m;
  row.rotation_y = cam.rotation_y_rad;
  const auto bbox = eval::projectBoxToImage(cam, calib.P2);
  const auto unclipped = eval::projectBoxToImage(cam, calib.P2, eval::ImageSize{1 << 20, 1 << 20});
  if (!bbox) {
    row.truncated = 2;
    row.bbox_2d.setZero();
  } else {
    row.bbox_2d = *bbox;
    row.truncated =
        unclipped && unclipped->isApprox(*bbox, 1e-9) && cam.bottom_center_rect_m.z() > 0.1 ? 0 : 1;
  }
  return row;
}

namespace {

/// What the export gathers frame by frame and writes once the run ends.
struct SequenceBuffers {
  eval::KittiTrackingSequence labels;
  std::vector<Eigen::Isometry3d> T_world_velo;
  std::vector<double> stamps_s;
  eval::DetectionsPerFrame detections;
  std::string sim_gt =
      "frame,track_id,name,class,points_on_object,visible_fraction,speed_mps,yaw_rate_radps,"
      "parked,x_m,y_m,z_m,length_m,width_m,height_m,yaw_rad\n";
};

/// KITTI's DontCare row of an object: its image box only, every 3D field at the devkit's "unset".
eval::KittiTrackingRow dontCareRow(const eval::KittiTrackingRow& label) {
  eval::KittiTrackingRow row;
  row.frame = label.frame;
  row.type = "DontCare";
  row.truncated = -1;
  row.occluded = -1;
  row.bbox_2d = label.bbox_2d;
  return row;
}

/// KITTI's annotators labelled the objects the laser scanner saw well enough to place a box and
/// marked the rest (too far, too few points) DontCare; the export draws that line where the
/// scenario's own evaluation does (`evaluation: min_points_on_object, max_range_m`), so a
/// detector compared on these labels is compared on the objects KITTI would hold.
void addLabel(SequenceBuffers& b, const GroundTruthObject& o, const Eigen::Isometry3d& T_world_velo,
              const eval::KittiCalib& calib, int k, const EvalSettings& eval) {
  if (o.points_on_object <= 0) return;
  const eval::KittiTrackingRow row = kittiLabelRow(o, T_world_velo, calib, k);
  const double range_m =
      transformBox(T_world_velo.inverse(), o.box_world).center_m.head<2>().norm();
  if (!o.ignored && o.points_on_object >= eval.min_points_on_object && range_m <= eval.max_range_m)
    b.labels.push_back(row);
  else if (row.truncated < 2)
    b.labels.push_back(dontCareRow(row));
}

void addGroundTruth(SequenceBuffers& b, const sim::SimFrame& f, const eval::KittiCalib& calib,
                    int k, const EvalSettings& eval) {
  b.T_world_velo.push_back(f.gt.T_world_ego);
  b.stamps_s.push_back(f.frame.stamp_s);
  for (const GroundTruthObject& o : f.gt.objects) {
    char line[256];
    std::snprintf(
        line, sizeof line, "%d,%d,%s,%s,%d,%.6f,%.4f,%.5f,%d,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.6f\n",
        k, o.id, o.name.c_str(), std::string(toString(o.cls)).c_str(), o.points_on_object,
        o.visible_fraction, o.speed_mps, o.yaw_rate_radps, o.parked ? 1 : 0,
        o.box_world.center_m.x(), o.box_world.center_m.y(), o.box_world.center_m.z(),
        o.box_world.length_m, o.box_world.width_m, o.box_world.height_m, o.box_world.yaw_rad);
    b.sim_gt += line;
    addLabel(b, o, f.gt.T_world_ego, calib, k, eval);
  }
}

/// Camera-0 poses T_cam0_camk (KITTI odometry convention) of the LiDAR poses.
std::vector<Eigen::Isometry3d> cameraPoses(const std::vector<Eigen::Isometry3d>& T_world_velo,
                                           const eval::KittiCalib& calib) {
  const Eigen::Affine3d T_cam_velo = eval::rectFromVelo(calib);
  std::vector<Eigen::Isometry3d> out;
  for (const auto& T : T_world_velo) {
    const Eigen::Isometry3d T_v0_vk = T_world_velo.front().inverse() * T;
    out.push_back(eval::nearestIsometry(T_cam_velo * T_v0_vk * T_cam_velo.inverse()));
  }
  return out;
}

void writeSequence(const fs::path& root, const std::string& seq, const SequenceBuffers& b,
                   const eval::KittiCalib& calib) {
  eval::writeFileAtomic(root / "label_02" / (seq + ".txt"),
                        eval::formatKittiTracking(b.labels, false));
  eval::writeFileAtomic(root / "calib" / (seq + ".txt"), calibText(calib));
  eval::writeKittiPoses(root / "poses" / (seq + ".txt"), cameraPoses(b.T_world_velo, calib));
  eval::writeFileAtomic(root / "poses" / "FRAME.txt", kPosesFrameNote);
  // The ego's ground truth as GPS/IMU records (the SUMO world is east-north-up): what the KITTI
  // devkit, pykitti and `slammot kitti` (its ego source when no --poses) read.
  eval::writeOxts(root / "oxts" / (seq + ".txt"),
                  eval::lidarPosesToOxts(b.T_world_velo, b.stamps_s, calib));
  eval::writeFileAtomic(root / "sim_gt" / (seq + ".csv"), b.sim_gt);
  // The emulator's detections in AB3DMOT's layout with their raw scores, a seqmap (frame count,
  // like the val seqmap) and the frame stamps: what a third-party tracker and `slammot kitti
  // --root OUT` read.
  eval::writeAb3dmotDetections(root / "detections", seq, b.detections, calib);
  // Every detection, the camera's view or not (2D box 0 outside it): what `slammot run` feeds
  // its methods, so a replay of these (`--detections OUT/detections_all`) sees the same input.
  eval::DetectionWriteOptions all;
  all.skip_outside_image = false;
  eval::writeAb3dmotDetections(root / "detections_all", seq, b.detections, calib, all);
  const int frames = static_cast<int>(b.stamps_s.size());
  eval::writeFileAtomic(root / "evaluate_tracking.seqmap",
                        seq + " empty 000000 " + frameName(frames) + "\n");
  std::string times;
  for (const double t : b.stamps_s) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6e\n", t);
    times += stamp;
  }
  eval::writeFileAtomic(root / "times" / (seq + ".txt"), times);
}

}  // namespace

ExportSummary exportKittiDataset(const ExportOptions& options, std::ostream& log) {
  if (options.out_dir.empty()) throw std::invalid_argument("export: --out is required");
  if (options.sequence.empty() || options.sequence.find('/') != std::string::npos)
    throw std::invalid_argument("export: bad sequence name '" + options.sequence + "'");
  const sim::ScenarioFile file = sim::loadScenarioFile(options.scenario);
  sim::Scenario scenario = file.scenario;
  if (options.seed) scenario.seed = *options.seed;
  // The emulator as `slammot run` drives it (SimFrameSource): same config, same seeded draws.
  sim::DetectorEmulator detector(exportDetector(options, file));
  const EvalSettings eval_settings =
      evalSettingsFromNode(fileBlock(file.yaml, "evaluation").node, file.scenario.file.string());
  const fs::path root = options.out_dir;
  RunFolder folder(root, false, "export", FolderClaim::kAsIs);
  const fs::path scans = root / "velodyne" / options.sequence;
  const fs::path times_dir = eval::pointTimesDir(root, options.sequence);
  for (const char* d : {"label_02", "calib", "poses", "sim_gt", "times", "oxts"})
    fs::create_directories(root / d);
  fs::create_directories(scans);
  fs::create_directories(times_dir);

  const eval::KittiCalib calib = syntheticKittiCalib();
  sim::SimulatedRun run(scenario);
  SequenceBuffers buffers;
  sim::SimFrame f;
  ExportSummary summary;
  while ((options.frames <= 0 || summary.frames < options.frames) && run.next(f)) {
    throwIfStopped();
    const int k = summary.frames;
    eval::writeVelodyneBin(scans / (frameName(k) + ".bin"), f.frame.points);
    if (f.frame.points.time_offset_s.size() == f.frame.points.size())
      eval::writePointTimes(times_dir / (frameName(k) + ".bin"), f.frame.points.time_offset_s);
    buffers.detections.push_back(detector.detect(f.frame, f.gt));
    summary.detections += static_cast<int>(buffers.detections.back().size());
    addGroundTruth(buffers, f, calib, k, eval_settings);
    ++summary.frames;
    if (summary.frames % 50 == 0) log << "export: " << summary.frames << " frames\n";
  }
  if (summary.frames == 0)
    throw std::runtime_error("export: " + scenario.name + " produced no frames");
  writeSequence(root, options.sequence, buffers, calib);
  summary.label_rows = static_cast<int>(
      std::count_if(buffers.labels.begin(), buffers.labels.end(),
                    [](const eval::KittiTrackingRow& r) { return r.type != "DontCare"; }));
  log << "export: " << scenario.name << " -> " << root.string() << " (sequence " << options.sequence
      << ", " << summary.frames << " frames, " << summary.label_rows << " label rows, "
      << summary.detections << " detections)\n";
  folder.complete();
  return summary;
}

}  // namespace slammot::driver
