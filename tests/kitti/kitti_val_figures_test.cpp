// The KITTI val replay (PointRCNN, ORB-SLAM3 poses) at the figures of eval/BENCHMARKS.md, so a
// later change cannot lose them silently. Margins: 0.005 on the rates, +3 ID switches.

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "driver/replay/kitti_command.hpp"
#include "test_paths.hpp"

namespace slammot::driver {
namespace {

struct Figures {
  double samota, best_mota, mota, hota;
  int idsw;
};

/// (method, class) -> figures at IoU 0.25, from the run's results.json.
std::map<std::pair<std::string, std::string>, Figures> runValReplay(const std::string& out) {
  const auto k = slammot::test::kittiDir();
  KittiCommandOptions o;
  o.root = k.string();
  o.detections = (k / "detections" / "pointrcnn_val").string();
  o.seqmap = (k / "seqmaps" / "evaluate_tracking.seqmap.val").string();
  o.poses = (k / "poses_orbslam3_estimated").string();
  o.methods = "conf,conf-pred,fg3dmot,ab3dmot";
  o.iou_thresholds = {0.25};
  o.out = out;
  o.force = true;
  o.quiet = true;
  std::ostringstream log, err;
  EXPECT_EQ(kittiCommand(o, log, err), 0) << err.str();
  std::ifstream in(out + "/results.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  std::map<std::pair<std::string, std::string>, Figures> f;
  for (const auto& m : r.at("methods")) {
    for (const auto& e : m.at("evaluations")) {
      const auto& c = e.at("combined");
      const auto& s = e.at("sweep");
      f[{m.at("method"), e.at("class")}] = {s.at("samota"), s.at("best_mota"), c.at("mota"),
                                            c.at("hota"), c.at("idsw")};
    }
  }
  return f;
}

TEST(KittiValFigures, ConfKeepsItsMeasuredFiguresAndLeadsAllBoxMotaAndHota) {
  SLAMMOT_REQUIRE_KITTI();
  const auto f = runValReplay(::testing::TempDir() + "/kitti_val_figures");
  // conf on val with the default lagged output (eval/BENCHMARKS.md, "Lagged output"): sAMOTA,
  // best MOTA, all-box MOTA, all-box HOTA, IDSW.
  const std::map<std::string, Figures> conf = {{"car", {0.9666, 0.8928, 0.7790, 0.7004, 2}},
                                               {"pedestrian", {0.8036, 0.7247, 0.6326, 0.5078, 5}},
                                               {"cyclist", {0.9848, 0.8932, 0.4258, 0.6263, 0}}};
  for (const auto& [cls, want] : conf) {
    ASSERT_TRUE(f.count({"conf", cls})) << cls;
    const Figures& got = f.at({"conf", cls});
    EXPECT_GE(got.samota, want.samota - 0.005) << cls;
    EXPECT_GE(got.best_mota, want.best_mota - 0.005) << cls;
    EXPECT_GE(got.mota, want.mota - 0.005) << cls;
    EXPECT_GE(got.hota, want.hota - 0.005) << cls;
    EXPECT_LE(got.idsw, want.idsw + 3) << cls;
    for (const std::string other : {"conf-pred", "fg3dmot", "ab3dmot"}) {
      EXPECT_GT(got.mota, f.at({other, cls}).mota) << cls << ": all-box MOTA vs " << other;
      EXPECT_GT(got.hota, f.at({other, cls}).hota) << cls << ": all-box HOTA vs " << other;
    }
  }
}

}  // namespace
}  // namespace slammot::driver
