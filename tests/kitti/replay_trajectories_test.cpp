// `slammot kitti` on a synthetic root (tracking-only, ego poses from oxts): beside each
// <method>/poses/<seq>.txt a TUM file of the same poses and FRAME.txt naming the LiDAR frame;
// a class without ground truth reads "no ground truth" in the table instead of MOTA 1 / HOTA 0.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "driver/replay/kitti_command.hpp"
#include "eval/kitti/poses.hpp"
#include "replay_test_util.hpp"

namespace slammot::driver {
namespace {

std::vector<std::vector<double>> numberLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> lines;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    lines.emplace_back();
    for (double x; s >> x;) lines.back().push_back(x);
  }
  return lines;
}

TEST(KittiReplayTrajectories, TumBesideKittiPosesAndTheFrameNamed) {
  test::TempDir dir("replay_tum");
  const auto root = dir.path() / "kitti", dets = dir.path() / "dets";
  test::writeSyntheticSequence(root, dets, "0000", 30, true, true);
  KittiCommandOptions o;
  o.root = root.string();
  o.detections = dets.string();
  o.methods = "conf";
  o.out = (dir.path() / "out").string();
  o.quiet = true;
  o.sweep = false;
  std::ostringstream out, err;
  ASSERT_EQ(kittiCommand(o, out, err), 0) << err.str();

  const auto poses = dir.path() / "out" / "conf" / "poses";
  const auto kitti = eval::readKittiPoses(poses / "0000.txt");
  const auto tum = numberLines(poses / "0000.tum");
  ASSERT_EQ(tum.size(), 30u);
  ASSERT_EQ(kitti.size(), 30u);
  for (std::size_t i = 0; i < tum.size(); ++i) {
    ASSERT_EQ(tum[i].size(), 8u);
    EXPECT_NEAR(tum[i][0], 0.1 * static_cast<double>(i), 1e-9);
    const Eigen::Quaterniond q(tum[i][7], tum[i][4], tum[i][5], tum[i][6]);
    EXPECT_NEAR((Eigen::Vector3d(tum[i][1], tum[i][2], tum[i][3]) - kitti[i].translation()).norm(),
                0, 1e-6);
    EXPECT_LT((q.toRotationMatrix() - kitti[i].rotation()).cwiseAbs().maxCoeff(), 1e-6) << i;
  }
  std::ifstream note_file(poses / "FRAME.txt");
  std::stringstream note;
  note << note_file.rdbuf();
  EXPECT_NE(note.str().find("LiDAR (velodyne) frame"), std::string::npos) << note.str();
  EXPECT_NE(note.str().find("oxts"), std::string::npos) << "names where the ego poses came from";

  // The synthetic root has cars only: Pedestrian and Cyclist have no ground truth.
  const std::string table = out.str();
  for (const char* cls : {"pedestrian", "cyclist"}) {
    const auto row = table.find(std::string("conf        ") + cls);
    ASSERT_NE(row, std::string::npos) << table;
    const std::string line = table.substr(row, table.find('\n', row) - row);
    EXPECT_NE(line.find("no ground truth (FP 0)"), std::string::npos) << line;
    EXPECT_EQ(line.find("1.0000"), std::string::npos) << line;
  }
  EXPECT_NE(table.find("conf        car        0.25  "), std::string::npos)
      << "cars scored: " << table;
}

}  // namespace
}  // namespace slammot::driver
