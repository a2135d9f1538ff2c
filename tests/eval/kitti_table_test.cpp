// The KITTI evaluation table and JSON for a class without ground truth (e.g. Cyclist on a
// sequence with none): no MOTA 1.0000 / HOTA 0.0000 row, "no ground truth" instead.

#include <gtest/gtest.h>

#include "eval/metrics/kitti_evaluation.hpp"

namespace slammot::eval {
namespace {

KittiClassReport report() {
  KittiClassReport r;
  r.cls = KittiClass::kCyclist;
  r.sequences = {"0001", "0002"};
  ClearMotResult with_gt;
  with_gt.tp = 8;
  with_gt.fn = 2;
  with_gt.num_gt = 10;
  with_gt.finalize();
  ClearMotResult without;  // no GT box; one track of the class: FP 1
  without.fp = 1;
  without.finalize();
  r.devkit_per_sequence = {with_gt, without};
  r.devkit = with_gt;
  return r;
}

TEST(KittiTable, ClassWithoutGroundTruthSaysSo) {
  KittiClassReport r = report();
  const std::string table = formatTable(r);
  EXPECT_NE(table.find("0002       no ground truth (FP 1)\n"), std::string::npos) << table;
  EXPECT_NE(table.find("0001        0.8000"), std::string::npos) << table;
  const nlohmann::json j = toJson(r);
  EXPECT_TRUE(j.at("has_ground_truth").get<bool>());
  EXPECT_FALSE(j.at("sequences").at(1).at("has_ground_truth").get<bool>());
  EXPECT_TRUE(j.at("sequences").at(1).contains("mota")) << "existing keys stay";

  r.devkit = r.devkit_per_sequence[1];
  EXPECT_NE(formatTable(r).find("combined   no ground truth"), std::string::npos) << formatTable(r);
  EXPECT_FALSE(toJson(r).at("has_ground_truth").get<bool>());
}

}  // namespace
}  // namespace slammot::eval
