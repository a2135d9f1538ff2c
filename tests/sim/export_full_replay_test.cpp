// Issue 17's round trip: `slammot export` a short run, replay the export in full mode
// (`slammot kitti --root EXPORT`: its scans with their firing times, LiDAR odometry, joint graph)
// and compare ATE and tracking figures with `slammot run` of the same scenario and seed.
//
// Tracking figures are compared on one evaluator: the run's own tracks (tracks.csv and its
// trajectories, the run folder's files) are written as KITTI results and scored by the KITTI
// evaluation on the export's label_02, exactly as the replay's are. (The run's results.json
// scores 360 degrees with its own ignore rules, the devkit only what label_02 holds: different
// figures by design, not a round-trip error.)
//
// Two replays, and why their tolerances differ (docs: README "Export round trip"):
//  * detections_all/ (every detection, as the run feeds its methods): the same input up to
//    text round-off (boxes %.6f m, scores %.6f; oxts 2e-6 m, oxts_test) and the class collapse
//    of the three-class AB3DMOT layout (van/truck/bus read back as car). ATE to 1e-5 m
//    (round-off moves a dynamic-box edge by < 1e-6 m); tracking counts equal but for one event.
//  * detections/ (the camera-cropped KITTI layout a real detector writes): the objects outside
//    the camera's view are neither tracked nor masked out of the odometry's scans. The ATE
//    moves by an amount of the order of that masking itself, so the tolerance is twice the
//    masking's effect measured here (run vs run --keep-dynamic-points); the tracking figures
//    differ where objects enter the view (the run's tracks are confirmed before, the replay's
//    are born there), so MOTA within the share of GT boxes in each new object's first frames.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "driver/export/kitti_export.hpp"
#include "driver/replay/kitti_command.hpp"
#include "driver/run/run_command.hpp"
#include "eval/kitti/calib.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/result_writer.hpp"
#include "eval/metrics/kitti_evaluation.hpp"
#include "eval/run_paths.hpp"

namespace slammot {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kScenario = "parked-street";  // parked and moving cars ahead of the ego
constexpr int kFrames = 40;
const char* const kMethods[] = {"conf", "separate"};

json readJson(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

const json& method(const json& results, const std::string& name) {
  for (const json& m : results.at("methods"))
    if (m.at("method") == name) return m;
  throw std::runtime_error("no method " + name);
}

/// The core blocks of run_config.json as `--set BLOCK.KEY=VALUE`: the replay runs each method
/// with the scenario's tracker/odometry/joint settings, as `slammot run` did.
std::vector<std::string> coreSets(const json& run_config) {
  std::vector<std::string> sets;
  for (const char* block : {"tracker", "odometry", "joint"}) {
    const std::string text = run_config.at(std::string(block) + "_yaml").get<std::string>();
    if (text.empty()) continue;
    for (const auto& kv : YAML::Load(text))
      sets.push_back(std::string(block) + "." + kv.first.as<std::string>() + "=" +
                     kv.second.as<std::string>());
  }
  return sets;
}

/// The run's tracks of `name` (tracks.csv) with its poses as KITTI result files in `dir`.
void writeRunTracksAsKitti(const fs::path& run, const std::string& name,
                           const eval::KittiCalib& calib, const fs::path& dir) {
  const auto poses = eval::readKittiPoses(run / "trajectories" / (name + "_ego_lidar.txt"));
  std::vector<std::vector<TrackOutput>> tracks(poses.size());
  std::ifstream in(run / "tracks.csv");
  std::string line;
  std::getline(in, line);  // method,frame,stamp_s,track_id,class,x,y,z,length,width,height,yaw,...
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    if (c.at(0) != name) continue;
    TrackOutput t;
    t.id = std::stoi(c.at(3));
    t.cls = parseObjectClass(c.at(4)).value();
    t.box_world.center_m = {std::stod(c.at(5)), std::stod(c.at(6)), std::stod(c.at(7))};
    t.box_world.length_m = std::stod(c.at(8));
    t.box_world.width_m = std::stod(c.at(9));
    t.box_world.height_m = std::stod(c.at(10));
    t.box_world.yaw_rad = std::stod(c.at(11));
    t.score = std::stod(c.at(13));
    tracks.at(static_cast<std::size_t>(std::stoi(c.at(1)))).push_back(t);
  }
  eval::writeKittiResultFile(dir, "0000", eval::tracksToKittiRows(tracks, poses, calib));
}

/// Car at IoU 0.25, the replay's headline evaluation, of the result files in `dir`.
json scoreCar(const fs::path& root, const fs::path& dir) {
  eval::writeFileAtomic(dir / "seqmap", "0000 empty 000000 " + std::to_string(kFrames - 1) + "\n");
  const auto data =
      eval::loadKittiDataset(root, dir, dir / "seqmap", eval::SeqmapLayout::kLastFrameIndex);
  eval::KittiEvalConfig ec;
  ec.threshold = ec.trackeval_threshold = 0.25;
  return eval::toJson(eval::evaluateKittiClass(data, ec)).at("combined");
}

json replayCar(const json& m) {
  for (const json& e : m.at("evaluations"))
    if (e.at("class") == "car" && e.at("iou_threshold") == 0.25) return e.at("combined");
  throw std::runtime_error("no car evaluation");
}

json replay(const fs::path& root, const std::string& detections,
            const std::vector<std::string>& sets, const fs::path& out) {
  driver::KittiCommandOptions o;
  o.root = root.string();  // calib, label_02, velodyne(+ point times), oxts, seqmap: the export's
  if (!detections.empty()) o.detections = (root / detections).string();
  o.methods = "conf,separate";
  o.mode = "full";
  o.sets = sets;
  o.sweep = false;
  o.out = out.string();
  o.quiet = true;
  std::ostringstream log, err;
  EXPECT_EQ(driver::kittiCommand(o, log, err), 0) << err.str();
  EXPECT_NE(log.str().find("full SLAMMOT"), std::string::npos) << log.str();
  return readJson(out / "results.json");
}

fs::path runScenario(const fs::path& out, bool keep_dynamic_points) {
  driver::RunOptions o;
  o.scenario = kScenario;
  o.methods = "conf,separate";
  o.frames = kFrames;
  o.out_dir = out;
  o.quiet = true;
  o.report = false;
  o.keep_dynamic_points = keep_dynamic_points;
  std::ostringstream log, err;
  EXPECT_EQ(driver::runCommand(o, log, err), 0) << err.str();
  return out;
}

TEST(KittiExportRoundTrip, FullModeReplayMatchesTheDirectRun) {
  const fs::path dir = fs::temp_directory_path() / "slammot_export_full_replay_test";
  fs::remove_all(dir);
  driver::ExportOptions options;
  options.scenario = kScenario;
  options.out_dir = dir / "export";
  options.frames = kFrames;
  std::ostringstream log;
  ASSERT_EQ(driver::exportKittiDataset(options, log).frames, kFrames);
  const fs::path run = runScenario(dir / "run", false);
  const fs::path run_keep = runScenario(dir / "run_keep", true);
  const json run_results = readJson(run / "results.json");
  const json keep_results = readJson(run_keep / "results.json");
  const std::vector<std::string> sets = coreSets(readJson(run / "run_config.json"));
  const json all = replay(options.out_dir, "detections_all", sets, dir / "replay_all");
  const json cam = replay(options.out_dir, "", sets, dir / "replay_cam");  // --root only
  const eval::KittiCalib calib = eval::readKittiCalib(options.out_dir / "calib" / "0000.txt");

  for (const std::string name : kMethods) {
    SCOPED_TRACE(name);
    const double ate_run = method(run_results, name).at("ate_rmse").get<double>();
    const double masking =
        std::abs(ate_run - method(keep_results, name).at("ate_rmse").get<double>());
    const json& m_all = method(all, name);
    const json& m_cam = method(cam, name);
    EXPECT_EQ(m_all.at("ate_reference"), "oxts x1");
    EXPECT_NEAR(m_all.at("ate_rmse").get<double>(), ate_run, 1e-5);
    EXPECT_NEAR(m_cam.at("ate_rmse").get<double>(), ate_run, 2.0 * masking + 1e-5);
    EXPECT_GT(masking, 1e-5);  // else the camera-crop bound above says nothing

    writeRunTracksAsKitti(run, name, calib, dir / ("run_kitti_" + name));
    const json run_car = scoreCar(options.out_dir, dir / ("run_kitti_" + name));
    const json all_car = replayCar(m_all), cam_car = replayCar(m_cam);
    ASSERT_GT(run_car.at("tp").get<int>(), 50);
    for (const char* count : {"tp", "fp", "fn", "idsw"})
      EXPECT_LE(std::abs(all_car.at(count).get<int>() - run_car.at(count).get<int>()), 1) << count;
    EXPECT_NEAR(all_car.at("mota").get<double>(), run_car.at("mota").get<double>(), 0.01);
    EXPECT_NEAR(all_car.at("hota").get<double>(), run_car.at("hota").get<double>(), 0.01);
    // Camera crop: a car entering the view costs the replay its first frames until a track is
    // confirmed there (the run's is confirmed before); allow 3 frames per GT object of the run.
    const double gt_boxes = run_car.at("tp").get<double>() + run_car.at("fn").get<double>();
    const double objects = run_car.at("mt").get<double>() + run_car.at("pt").get<double>() +
                           run_car.at("ml").get<double>();
    const double entry_share = 3.0 * objects / gt_boxes;
    EXPECT_NEAR(cam_car.at("mota").get<double>(), run_car.at("mota").get<double>(), entry_share);
    std::printf(
        "%s: ATE run %.9f (keep-dynamic masking effect %.6f), replay all %.9f, camera %.9f;"
        " car MOTA run %.4f, all %.4f, camera %.4f (tolerance %.3f)\n",
        name.c_str(), ate_run, masking, m_all.at("ate_rmse").get<double>(),
        m_cam.at("ate_rmse").get<double>(), run_car.at("mota").get<double>(),
        all_car.at("mota").get<double>(), cam_car.at("mota").get<double>(), entry_share);
  }
}

}  // namespace
}  // namespace slammot
