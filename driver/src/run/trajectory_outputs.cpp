#include "driver/run/trajectory_outputs.hpp"

#include "driver/run/method_evaluation.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/trajectory/tum_file.hpp"

namespace slammot::driver {
namespace {

constexpr const char* kFramesNote =
    "Ego trajectories of this run, one pose per frame, in the same frame order in every file.\n"
    "Pose: the LiDAR (= ego) frame, x forward, y left, z up, in the scenario's world frame\n"
    "(SUMO network, ENU metres). T_world_lidar, 6-DoF.\n"
    "  gt_ego.*           ground truth\n"
    "  <method>_ego.*     the method's estimate, moved by the known start (its first pose put on\n"
    "                     the ground truth's first pose, nothing else fitted): the frame in which\n"
    "                     results.json's ate_rmse / ate_mean are measured\n"
    "  *.tum              TUM RGB-D: t x y z qx qy qz qw (t = simulation time, s)\n"
    "  *_lidar.txt        KITTI odometry layout: row-major 3x4 [R|t] of T_world_lidar (world =\n"
    "                     the scenario's, not the first pose)\n"
    "ATE as results.json states it: evo_ape tum gt_ego.tum <method>_ego.tum\n"
    "(no --align, no --correct_scale; --align_origin gives the same figure).\n";

void addTrajectory(std::vector<std::pair<std::string, std::string>>& files, const std::string& name,
                   const Trajectory& poses) {
  std::vector<Eigen::Isometry3d> matrices;
  matrices.reserve(poses.size());
  for (const auto& p : poses) matrices.push_back(p.T_world_ego);
  files.emplace_back("trajectories/" + name + "_ego.tum", eval::formatTumTrajectory(poses));
  files.emplace_back("trajectories/" + name + "_ego_lidar.txt", eval::formatKittiPoses(matrices));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> runTrajectoryFiles(const RunRecord& run) {
  std::vector<std::pair<std::string, std::string>> files;
  if (run.stream.gt.empty()) return files;
  Trajectory gt;
  for (const auto& g : run.stream.gt) gt.push_back({g.stamp_s, g.T_world_ego});
  addTrajectory(files, "gt", gt);
  for (const auto& m : run.methods) {
    if (m.estimate.size() != gt.size()) continue;
    const Eigen::Isometry3d T_start = knownStartAlignment(run, m);
    Trajectory est = gt;  // the frame's stamp: ATE pairs poses by frame, evo by stamp
    for (std::size_t f = 0; f < est.size(); ++f)
      est[f].T_world_ego = T_start * m.estimate[f].T_world_ego;
    addTrajectory(files, m.method, est);
  }
  files.emplace_back("trajectories/FRAMES.txt", kFramesNote);
  return files;
}

}  // namespace slammot::driver
