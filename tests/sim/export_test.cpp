// `slammot export` round trip: a short smoke run written in KITTI layout and read back with the
// project's KITTI readers gives the simulator's boxes, scans and poses within print precision.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "driver/export/kitti_export.hpp"
#include "driver/replay/kitti_command.hpp"
#include "eval/kitti/calib.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "eval/kitti/velodyne.hpp"
#include "sim/simulation.hpp"
#include "slammot/core/angles.hpp"
#include "slammot/core/conversions.hpp"

namespace slammot {
namespace {

namespace fs = std::filesystem;

TEST(KittiExport, RoundTripThroughTheProjectReaders) {
  const fs::path out = fs::temp_directory_path() / "slammot_export_test";
  fs::remove_all(out);
  driver::ExportOptions options;
  options.scenario = "smoke";
  options.out_dir = out;
  options.sequence = "0003";
  options.frames = 12;
  std::ostringstream log;
  const driver::ExportSummary summary = driver::exportKittiDataset(options, log);
  ASSERT_EQ(summary.frames, 12);
  ASSERT_GT(summary.label_rows, 12);

  const eval::KittiCalib calib = eval::readKittiCalib(out / "calib" / "0003.txt");
  const Eigen::Affine3d T_rect_velo = eval::rectFromVelo(calib);
  const auto labels =
      eval::readKittiTrackingFile(out / "label_02" / "0003.txt", eval::KittiTrackingKind::kLabels);
  const auto velo_poses =
      eval::posesOfMountedSensor(eval::readKittiPoses(out / "poses" / "0003.txt"), T_rect_velo);
  ASSERT_EQ(velo_poses.size(), 12u);
  std::map<std::pair<int, int>, eval::KittiTrackingRow> by_key;
  for (const auto& row : labels)
    if (row.type != "DontCare") by_key[{row.frame, row.track_id}] = row;

  // The same run again (deterministic), compared with what was read back.
  sim::SimulatedRun run(sim::loadScenario("smoke"));
  sim::SimFrame f;
  Eigen::Isometry3d T_world_velo0 = Eigen::Isometry3d::Identity();
  int compared = 0;
  for (int k = 0; k < 12; ++k) {
    ASSERT_TRUE(run.next(f));
    if (k == 0) T_world_velo0 = f.gt.T_world_ego;
    const Eigen::Isometry3d T_v0_vk = T_world_velo0.inverse() * f.gt.T_world_ego;
    EXPECT_LT((velo_poses[k].matrix() - T_v0_vk.matrix()).cwiseAbs().maxCoeff(), 1e-6);
    char name[16];
    std::snprintf(name, sizeof name, "%06d.bin", k);
    const PointCloud scan = eval::readVelodyneBin(out / "velodyne" / "0003" / name);
    ASSERT_EQ(scan.size(), f.frame.points.size());
    EXPECT_EQ(scan.xyz_m, f.frame.points.xyz_m);
    for (const GroundTruthObject& o : f.gt.objects) {
      auto it = by_key.find({k, o.id});
      const double range_m =
          transformBox(f.gt.T_world_ego.inverse(), o.box_world).center_m.head<2>().norm();
      const bool scored = o.points_on_object >= 5 && range_m <= 80.0;  // smoke's evaluation block
      ASSERT_EQ(it != by_key.end(), scored) << o.name << " frame " << k;
      if (it == by_key.end()) continue;
      const eval::KittiTrackingRow& row = it->second;
      KittiCameraBox cam;
      cam.bottom_center_rect_m = row.location;
      cam.h_m = row.h;
      cam.w_m = row.w;
      cam.l_m = row.l;
      cam.rotation_y_rad = row.rotation_y;
      const Box3 read = kittiCameraToLidar(cam, T_rect_velo);
      const Box3 truth = transformBox(f.gt.T_world_ego.inverse(), o.box_world);
      EXPECT_LT((read.center_m - truth.center_m).norm(), 1e-5) << o.name;
      EXPECT_NEAR(read.length_m, truth.length_m, 1e-5);
      EXPECT_NEAR(read.width_m, truth.width_m, 1e-5);
      EXPECT_NEAR(read.height_m, truth.height_m, 1e-5);
      EXPECT_NEAR(angleDiff(read.yaw_rad, truth.yaw_rad), 0.0, 1e-5);
      EXPECT_EQ(row.type, driver::kittiTypeName(o.cls));
      ++compared;
    }
  }
  EXPECT_EQ(compared, summary.label_rows);
  EXPECT_TRUE(fs::exists(out / "sim_gt" / "0003.csv"));
}

// The export is a KITTI tracking root a tracker can run on: the emulator's detections, a seqmap
// and the poses; `slammot kitti` replays and scores it.
TEST(KittiExport, WritesDetectionsAndASeqmapThatTheReplayScores) {
  const fs::path out = fs::temp_directory_path() / "slammot_export_replay_test";
  fs::remove_all(out);
  driver::ExportOptions options;
  options.scenario = "smoke";
  options.out_dir = out;
  options.frames = 40;
  std::ostringstream log;
  const driver::ExportSummary summary = driver::exportKittiDataset(options, log);
  ASSERT_GT(summary.detections, 40);
  int lines = 0;
  for (const char* cls : {"Car", "Pedestrian", "Cyclist"}) {
    const fs::path file = out / "detections" / cls / "0000.txt";
    ASSERT_TRUE(fs::exists(file)) << file;
    std::ifstream det(file);
    for (std::string row; std::getline(det, row);) lines += row.empty() ? 0 : 1;
  }
  // The AB3DMOT layout holds what the camera sees (writeAb3dmotDetections drops the rest).
  EXPECT_GT(lines, 20);
  EXPECT_LE(lines, summary.detections);
  EXPECT_TRUE(fs::exists(out / "times" / "0000.txt"));
  std::ifstream seqmap(out / "evaluate_tracking.seqmap");
  std::string line;
  std::getline(seqmap, line);
  EXPECT_EQ(line, "0000 empty 000000 000040");

  driver::KittiCommandOptions o;
  o.root = out.string();
  o.detections = (out / "detections").string();
  o.seqmap = (out / "evaluate_tracking.seqmap").string();
  o.poses = (out / "poses").string();
  o.methods = "conf,ab3dmot";
  o.mode = "tracking";
  o.out = (out / "replay").string();
  o.quiet = true;
  std::ostringstream replay_log, err;
  ASSERT_EQ(driver::kittiCommand(o, replay_log, err), 0) << err.str();
  std::ifstream in(out / "replay" / "results.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  bool scored = false;
  for (const auto& m : r.at("methods")) {
    for (const auto& e : m.at("evaluations")) {
      if (e.at("class") != "car" || e.at("iou_threshold") != 0.25) continue;
      // smoke's cars in view are a van and a truck, which the car class counts as ignored
      // neighbours: matched boxes show the detections, poses and calibration agree.
      const auto& c = e.at("combined");
      EXPECT_GT(c.at("tp").get<int>() + c.at("tp_ignored").get<int>(), 25) << m.at("method");
      scored = true;
    }
  }
  EXPECT_TRUE(scored);
}

}  // namespace
}  // namespace slammot
