#include <gtest/gtest.h>

#include <sstream>

#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "eval/metrics/kitti_protocol.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

const char* kLabel =
    "0 -1 DontCare -1 -1 -10.000000 356.400000 195.810000 374.100000 216.650000 -1000.000000 "
    "-1000.000000 -1000.000000 -10.000000 -1.000000 -1.000000 -1.000000\n"
    "0 2 Car 0 0 -1.793451 296.744956 161.752147 455.226042 292.372804 2.000000 1.823255 "
    "4.433886 -4.552284 1.858523 13.410495 -2.115488\n";

KittiTrackingSequence parse(const std::string& text, KittiTrackingKind kind) {
  std::istringstream in(text);
  return parseKittiTracking(in, "mem.txt", kind);
}

std::string errorOf(const std::string& text, KittiTrackingKind kind = KittiTrackingKind::kResults) {
  try {
    parse(text, kind);
  } catch (const KittiParseError& e) {
    return e.what();
  }
  return "";
}

TEST(TrackingFile, ParsesLabels) {
  const auto rows = parse(kLabel, KittiTrackingKind::kLabels);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].type, "DontCare");
  EXPECT_EQ(rows[0].track_id, -1);
  EXPECT_EQ(rows[1].track_id, 2);
  EXPECT_DOUBLE_EQ(rows[1].bbox_2d[3], 292.372804);
  EXPECT_DOUBLE_EQ(rows[1].location.z(), 13.410495);
  EXPECT_DOUBLE_EQ(rows[1].rotation_y, -2.115488);
  EXPECT_FALSE(rows[1].has_score);
}

TEST(TrackingFile, FormatRoundTripsWithScore) {
  auto rows = parse(kLabel, KittiTrackingKind::kLabels);
  rows[1].score = 7.25;
  const auto again = parse(formatKittiTracking(rows, true), KittiTrackingKind::kResults);
  ASSERT_EQ(again.size(), rows.size());
  EXPECT_TRUE(again[1].has_score);
  EXPECT_DOUBLE_EQ(again[1].score, 7.25);
  EXPECT_NEAR((again[1].location - rows[1].location).norm(), 0.0, 1e-6);
  EXPECT_EQ(again[0].type, "DontCare");
}

TEST(TrackingFile, ErrorsNameFileLineAndColumn) {
  std::string bad = kLabel;
  bad.replace(bad.find("4.433886"), 8, "4.43x886");
  const std::string msg = errorOf(bad);
  EXPECT_NE(msg.find("mem.txt:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("field 13 (length)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("4.43x886"), std::string::npos) << msg;
  // The character column where that field starts.
  const std::string line2 = bad.substr(bad.find('\n') + 1);
  const std::string col = ":" + std::to_string(line2.find("4.43x886") + 1) + ":";
  EXPECT_NE(msg.find("mem.txt:2" + col), std::string::npos) << msg;
}

TEST(TrackingFile, TruncatedLineIsAnError) {
  std::string cut = kLabel;
  cut = cut.substr(0, cut.rfind(" 13.410495"));
  const std::string msg = errorOf(cut);
  EXPECT_NE(msg.find("mem.txt:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("got 15"), std::string::npos) << msg;
}

TEST(TrackingFile, NonFiniteAndDuplicateIdsAreErrors) {
  std::string nan = kLabel;
  nan.replace(nan.find("-2.115488"), 9, "nan");
  EXPECT_NE(errorOf(nan).find("field 17 (rotation_y)"), std::string::npos);
  const std::string line = std::string(kLabel).substr(std::string(kLabel).find('\n') + 1);
  const std::string dup = errorOf(line + line);
  EXPECT_NE(dup.find("mem.txt:2:"), std::string::npos) << dup;
  EXPECT_NE(dup.find("appears twice"), std::string::npos) << dup;
  EXPECT_EQ(errorOf(line + line, KittiTrackingKind::kLabels), "");
}

TEST(TrackingFile, MissingFileNamesIt) {
  try {
    readKittiTrackingFile("/nonexistent/0001.txt", KittiTrackingKind::kLabels);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/0001.txt"), std::string::npos);
  }
}

TEST(Seqmap, BothLayouts) {
  std::istringstream a("0001 empty 000000 000446\n0006 empty 000000 000269\n");
  const auto idx = parseSeqmap(a, "a", SeqmapLayout::kLastFrameIndex);
  ASSERT_EQ(idx.size(), 2u);
  EXPECT_EQ(idx[0].last_frame, 446);
  std::istringstream b("0001 empty 000000 000447\n");
  EXPECT_EQ(parseSeqmap(b, "b", SeqmapLayout::kFrameCount)[0].last_frame, 446);
  EXPECT_EQ(guessSeqmapLayout({{"0001", 0, 447}}, {446}), SeqmapLayout::kFrameCount);
  EXPECT_EQ(guessSeqmapLayout({{"0001", 0, 446}}, {446}), SeqmapLayout::kLastFrameIndex);
  std::istringstream c("0001 empty 000000\n");
  EXPECT_THROW(parseSeqmap(c, "c", SeqmapLayout::kFrameCount), KittiParseError);
}

TEST(Seqmap, SharedFilesHaveTheDocumentedLayouts) {
  SLAMMOT_REQUIRE_KITTI();
  const auto dir = test::kittiDir() / "seqmaps";
  const auto training =
      readSeqmap(dir / "evaluate_tracking.seqmap.training", SeqmapLayout::kLastFrameIndex);
  const auto val = readSeqmap(dir / "evaluate_tracking.seqmap.val", SeqmapLayout::kFrameCount);
  EXPECT_EQ(training.size(), 21u);
  EXPECT_EQ(val.size(), 11u);
  // Sequence 0001 has frames 0..446 in both.
  EXPECT_EQ(training[1].last_frame, 446);
  EXPECT_EQ(val[0].sequence, "0001");
  EXPECT_EQ(val[0].last_frame, 446);
}

TEST(KittiProtocol, CameraBoxIsUprightWithBottomAtLocation) {
  KittiTrackingRow r;
  r.location = {1.0, 1.7, 20.0};
  r.h = 1.5;
  r.w = 1.6;
  r.l = 4.0;
  r.rotation_y = 0.3;
  const Box3 b = kittiRowToCameraBox(r);
  EXPECT_DOUBLE_EQ(b.center_m.z(), -1.7 + 0.75);
  EXPECT_DOUBLE_EQ(b.yaw_rad, -0.3);
  // The length axis is the camera's rotated x axis: (cos ry, -sin ry) in (x, z).
  EXPECT_NEAR(b.heading().x(), std::cos(0.3), 1e-12);
  EXPECT_NEAR(b.heading().y(), -std::sin(0.3), 1e-12);
}

TEST(KittiProtocol, DontCareAndNeighbourRules) {
  const auto gt = parse(std::string(kLabel) +
                            "0 3 Van 0 0 0 600 150 700 250 2 2 5 5 1.8 20 0\n"
                            "0 4 Car 2 0 0 800 150 900 250 1.5 1.6 4 9 1.8 20 0\n",
                        KittiTrackingKind::kLabels);
  // Track 7 lies inside the DontCare box, track 8 is 20 px tall, track 9 is a Van.
  const auto res = parse(
      "0 7 Car 0 0 0 358 197 372 215 1.5 1.6 4 -20 1.8 40 0 1\n"
      "0 8 Car 0 0 0 100 100 140 120 1.5 1.6 4 20 1.8 40 0 1\n"
      "0 9 Van 0 0 0 600 150 700 250 2 2 5 -9 1.8 20 0 1\n",
      KittiTrackingKind::kResults);
  KittiProtocolConfig cfg;
  const MotSequence seq = buildKittiSequence("t", gt, res, 1, cfg);
  ASSERT_EQ(seq.frames[0].gt.size(), 3u);
  EXPECT_FALSE(seq.frames[0].gt[0].ignored);  // the Car
  EXPECT_TRUE(seq.frames[0].gt[1].ignored);   // Van: neighbour of Car
  EXPECT_TRUE(seq.frames[0].gt[2].ignored);   // truncation 2 > 0
  ASSERT_EQ(seq.frames[0].tracks.size(), 3u);
  for (const auto& t : seq.frames[0].tracks) EXPECT_TRUE(t.ignorable) << t.id;
  ClearMotConfig clear;
  clear.protocol = ClearMotProtocol::kKittiDevkit;
  clear.threshold = 0.25;
  const auto r = evaluateClearMot(seq, clear);
  EXPECT_EQ(r.fp, 0);
  EXPECT_EQ(r.fn, 1);  // the Car has no match
  EXPECT_EQ(r.num_gt, 1);
  cfg.protocol = ClearMotProtocol::kTrackEval;  // TrackEval loads only the class's own boxes
  EXPECT_EQ(buildKittiSequence("t", gt, res, 1, cfg).frames[0].tracks.size(), 2u);
}

}  // namespace
}  // namespace slammot::eval
