#include "eval/kitti/result_writer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "eval/kitti/calib.hpp"
#include "kitti_test_util.hpp"
#include "slammot/core/angles.hpp"
#include "slammot/core/conversions.hpp"
#include "slammot/core/se3.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

/// Test-local reading of label_02 lines (the project's reader lives with the evaluator).
KittiTrackingSequence readLabelsForTest(const std::filesystem::path& path) {
  std::istringstream in(test::readText(path));
  KittiTrackingSequence rows;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    KittiTrackingRow r;
    ls >> r.frame >> r.track_id >> r.type >> r.truncated >> r.occluded >> r.alpha >> r.bbox_2d[0] >>
        r.bbox_2d[1] >> r.bbox_2d[2] >> r.bbox_2d[3] >> r.h >> r.w >> r.l >> r.location.x() >>
        r.location.y() >> r.location.z() >> r.rotation_y;
    if (ls.fail()) continue;
    if (ls >> r.score) r.has_score = true;
    rows.push_back(r);
  }
  return rows;
}

double iou2d(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const double iw = std::max(0.0, std::min(a[2], b[2]) - std::max(a[0], b[0]));
  const double ih = std::max(0.0, std::min(a[3], b[3]) - std::max(a[1], b[1]));
  const double inter = iw * ih;
  return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter);
}

struct LabelTracks {
  std::vector<std::vector<TrackOutput>> per_frame;
  std::vector<const KittiTrackingRow*> source;  // label row of each track, in output order
};

LabelTracks labelsAsTracks(const KittiTrackingSequence& labels, const KittiCalib& calib) {
  LabelTracks out;
  const Eigen::Affine3d T_rect_velo = rectFromVelo(calib);
  for (const KittiTrackingRow& r : labels) {
    const auto cls = parseObjectClass(r.type);
    if (r.track_id < 0 || !cls) continue;
    if (static_cast<std::size_t>(r.frame) >= out.per_frame.size())
      out.per_frame.resize(r.frame + 1);
    TrackOutput t;
    t.id = r.track_id;
    t.cls = *cls;
    t.box_world = kittiCameraToLidar({r.location, r.h, r.w, r.l, r.rotation_y}, T_rect_velo);
    t.score = 0.5 + 0.01 * (r.track_id % 50);
    out.per_frame[r.frame].push_back(t);
    out.source.push_back(&r);
  }
  return out;
}

/// The rows as the devkit reads them back: through the 18-column text.
KittiTrackingSequence formatAndRead(const KittiTrackingSequence& rows) {
  std::istringstream in(formatKittiResultRows(rows));
  KittiTrackingSequence out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::vector<std::string> cols;
    for (std::string c; ls >> c;) cols.push_back(c);
    KittiTrackingRow r;
    r.frame = std::stoi(cols[0]);
    r.track_id = std::stoi(cols[1]);
    r.score = std::stod(cols[17]);
    out.push_back(r);
  }
  return out;
}

std::vector<double> scoresOf(const KittiTrackingSequence& rows, int id) {
  std::vector<double> out;
  for (const auto& r : rows)
    if (r.track_id == id) out.push_back(r.score);
  return out;
}

TEST(KittiResultWriter, LabelsThroughTheTrackerOutputPathComeBackAsLabels) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  const KittiTrackingSequence labels = readLabelsForTest(test::kittiDir() / "label_02/0000.txt");
  const LabelTracks tracks = labelsAsTracks(labels, calib);
  const KittiTrackingSequence rows = tracksToKittiRows(tracks.per_frame, {}, calib);
  ASSERT_EQ(rows.size(), tracks.source.size());  // every labelled object is in the image
  std::vector<double> alpha_err, iou_clear;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const KittiTrackingRow& label = *tracks.source[i];
    EXPECT_EQ(rows[i].frame, label.frame);
    EXPECT_EQ(rows[i].track_id, label.track_id);
    EXPECT_LT((rows[i].location - label.location).norm(), 1e-9);
    EXPECT_NEAR(angleDiff(rows[i].rotation_y, label.rotation_y), 0.0, 1e-9);
    EXPECT_TRUE(rows[i].has_score);
    alpha_err.push_back(std::abs(angleDiff(rows[i].alpha, label.alpha)));
    if (label.truncated == 0 && label.occluded == 0)
      iou_clear.push_back(iou2d(rows[i].bbox_2d, label.bbox_2d));
  }
  std::sort(alpha_err.begin(), alpha_err.end());
  std::sort(iou_clear.begin(), iou_clear.end());
  EXPECT_LT(alpha_err[alpha_err.size() / 2], 0.0055);  // median: annotation noise
  EXPECT_GT(iou_clear[iou_clear.size() / 10], 0.7);    // 90% of unoccluded boxes
}

TEST(KittiResultWriter, WorldFrameTracksGiveTheSameRows) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  const KittiTrackingSequence labels = readLabelsForTest(test::kittiDir() / "label_02/0000.txt");
  LabelTracks tracks = labelsAsTracks(labels, calib);
  const auto sensor_rows = tracksToKittiRows(tracks.per_frame, {}, calib);
  std::vector<Eigen::Isometry3d> T_world_ego;
  for (std::size_t f = 0; f < tracks.per_frame.size(); ++f) {
    T_world_ego.push_back(poseFromXyzRpy(3.0 * f, -0.2 * f, 0.01 * f, 0, 0, 0.02 * f));
    for (TrackOutput& t : tracks.per_frame[f])
      t.box_world = transformBox(T_world_ego.back(), t.box_world);
  }
  const auto world_rows = tracksToKittiRows(tracks.per_frame, T_world_ego, calib);
  ASSERT_EQ(world_rows.size(), sensor_rows.size());
  for (std::size_t i = 0; i < world_rows.size(); ++i) {
    EXPECT_LT((world_rows[i].location - sensor_rows[i].location).norm(), 1e-9);
    EXPECT_LT((world_rows[i].bbox_2d - sensor_rows[i].bbox_2d).norm(), 1e-6);
  }
  EXPECT_THROW(tracksToKittiRows(tracks.per_frame, {Eigen::Isometry3d::Identity()}, calib),
               std::invalid_argument);
}

TEST(KittiResultWriter, SkipsTracksBehindTheCameraAndWritesEighteenColumns) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  TrackOutput ahead, behind;
  ahead.id = 3;
  ahead.cls = ObjectClass::kPedestrian;
  ahead.box_world = {Eigen::Vector3d(12, 1, -0.8), 0.8, 0.6, 1.7, 0.4};
  ahead.score = 0.875;
  behind = ahead;
  behind.id = 4;
  behind.box_world.center_m.x() = -12;
  const auto rows = tracksToKittiRows({{}, {ahead, behind}}, {}, calib);
  ASSERT_EQ(rows.size(), 1u);
  const std::string text = formatKittiResultRows(rows);
  std::istringstream ls(text);
  std::vector<std::string> cols;
  for (std::string c; ls >> c;) cols.push_back(c);
  ASSERT_EQ(cols.size(), 18u);
  EXPECT_EQ(cols[0], "1");
  EXPECT_EQ(cols[1], "3");
  EXPECT_EQ(cols[2], "Pedestrian");
  EXPECT_EQ(cols[17], "0.875000");
  EXPECT_GT(std::stod(cols[9]) - std::stod(cols[7]), 25.0);  // taller than the evaluators' 25 px

  test::TempDir dir("results");
  writeKittiResultFile(dir.path() / "data", "0007", {});
  ASSERT_TRUE(std::filesystem::exists(dir.path() / "data/0007.txt"));
  EXPECT_EQ(std::filesystem::file_size(dir.path() / "data/0007.txt"), 0u);
  writeKittiResultFile(dir.path() / "data", "0001", rows);
  EXPECT_EQ(test::readText(dir.path() / "data/0001.txt"), text);
}

/// The devkit's mean of a track as AB3DMOT's evaluator computes it at every threshold: the
/// scores read back from the file, summed in file order, divided by the count.
double devkitMean(const std::vector<double>& scores) {
  double sum = 0.0;
  for (double v : scores) sum += v;
  return sum / static_cast<double>(scores.size());
}

TEST(KittiResultWriter, EveryRowOfATrackCarriesItsMeanScoreWhichSurvivesReaveraging) {
  KittiTrackingSequence rows;
  for (int f = 0; f < 271; ++f) {  // one long track with a varying score, one short one
    KittiTrackingRow r;
    r.frame = f;
    r.track_id = 7;
    r.type = "Car";
    r.score = 11.0 + 0.9 * std::sin(0.37 * f) + 1e-3 * (f % 13);
    rows.push_back(r);
    if (f < 5) {
      r.track_id = 9;
      r.score = -0.3 + 0.01 * f;
      rows.push_back(r);
    }
  }
  KittiTrackingSequence written = rows;
  useTrackMeanScores(written);
  std::vector<double> mean7, mean9;
  for (const auto& r : formatAndRead(written)) (r.track_id == 7 ? mean7 : mean9).push_back(r.score);
  // One score per track, on the grid, and the devkit's re-averaging gives it back exactly.
  EXPECT_EQ(*std::min_element(mean7.begin(), mean7.end()),
            *std::max_element(mean7.begin(), mean7.end()));
  EXPECT_EQ(std::fmod(mean7.front() / kTrackScoreQuantum, 1.0), 0.0);
  EXPECT_NEAR(mean7.front(), devkitMean(scoresOf(rows, 7)), 0.5 * kTrackScoreQuantum);
  EXPECT_NEAR(mean9.front(), devkitMean(scoresOf(rows, 9)), 0.5 * kTrackScoreQuantum);
  std::vector<double> again(mean7.size(), devkitMean(mean7));
  EXPECT_EQ(devkitMean(again), mean7.front());
  // Without the rule the re-averaged mean of this track drifts off its own value: the case the
  // rule exists for (a threshold equal to the mean then drops the track).
  const double m1 = devkitMean(scoresOf(formatAndRead(rows), 7));
  EXPECT_NE(devkitMean(std::vector<double>(mean7.size(), m1)), m1);
}

}  // namespace
}  // namespace slammot::eval
