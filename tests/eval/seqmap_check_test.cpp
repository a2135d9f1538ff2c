// Seqmaps are validated: duplicates, names that are not plain file names, absurd frames, and
// frame ranges that disagree with the labels (an error, or a warning when allowed). An empty
// ground-truth file is a warning that names it.

#include <gtest/gtest.h>

#include <sstream>

#include "eval/kitti/input_warnings.hpp"
#include "eval/kitti/seqmap_check.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "eval/metrics/kitti_evaluation.hpp"
#include "kitti/kitti_test_util.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using slammot::test::expectParseError;

std::vector<SeqmapEntry> parse(const std::string& text) {
  std::istringstream in(text);
  return parseSeqmap(in, "s", SeqmapLayout::kLastFrameIndex);
}

/// Collects warnings for the lifetime of the object.
struct Warnings {
  std::vector<std::string> seen;
  Warnings() {
    setInputWarningSink([this](const std::string& m) { seen.push_back(m); });
  }
  ~Warnings() { setInputWarningSink({}); }
};

TEST(SeqmapCheck, DuplicatesAndUnsafeNamesAreErrors) {
  expectParseError([] { parse("0001 empty 0 10\n0002 empty 0 5\n0001 empty 0 10\n"); }, "s", 3, 1,
                   "0001 listed twice (first on line 1)");
  expectParseError([] { parse("../../../esc empty 0 10\n"); }, "s", 1, 1, "contains '..'");
  expectParseError([] { parse("a/b empty 0 10\n"); }, "s", 1, 1, "contains a path separator");
  expectParseError([] { parse("..\n"); }, "s", 1, 1, "expected 4 columns");
  expectParseError([] { parse("0001 empty 0 99999999999999999999\n"); }, "s", 1, 14,
                   "frame number");
  expectParseError([] { parse("0001 empty 0 5000000\n"); }, "s", 1, 14, "field 4 (frame)");
  EXPECT_EQ(unsafeSequenceName("0001"), std::nullopt);
  EXPECT_NE(unsafeSequenceName("."), std::nullopt);
}

TEST(SeqmapCheck, RangesMustEndAtTheLastLabelledFrame) {
  const std::vector<SeqmapEntry> e = {{"0001", 0, 446}, {"0006", 0, 300}, {"0007", 0, 10}};
  const auto m = seqmapLabelMismatches(e, {446, 269, -1});  // 0007: no labels, not checked
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find("sequence 0006: seqmap frames 0..300 but the labels end at frame 269"),
            std::string::npos)
      << m[0];
  expectParseError(
      [&] {
        checkSeqmapAgainstLabels(e, {446, 269, -1}, "s", false);
      },
      "s", 0, 0, "--allow-seqmap-mismatch");
  Warnings w;
  checkSeqmapAgainstLabels(e, {446, 269, -1}, "s", true);
  ASSERT_EQ(w.seen.size(), 1u);
  EXPECT_NE(w.seen[0].find("0006"), std::string::npos);
  EXPECT_TRUE(seqmapLabelMismatches(e, {446, 300, 3}).size() == 1u);  // 0007 cut at 10 of 3
}

TEST(SeqmapCheck, EvalRejectsAMismatchUnlessAllowedAndWarnsOnEmptyGroundTruth) {
  test::TempDir dir("seqmap_eval");
  const auto gt = dir.path() / "label_02";
  const std::string car =
      " 2 Car 0 0 -1.79 296.7 161.8 455.2 292.4 2.0 1.82 4.43 -4.55 1.86 13.41 -2.12\n";
  test::writeText(gt / "0000.txt", "0" + car + "4" + car);
  test::writeText(gt / "0001.txt", "");
  test::writeText(dir.path() / "res/0000.txt", "0" + car);
  test::writeText(dir.path() / "res/0001.txt", "");
  test::writeText(dir.path() / "ok", "0000 empty 0 4\n0001 empty 0 9\n");
  test::writeText(dir.path() / "long", "0000 empty 0 9\n0001 empty 0 9\n");
  Warnings w;
  const KittiDataset d = loadKittiDataset(gt, dir.path() / "res", dir.path() / "ok");
  EXPECT_EQ(d.num_frames[0], 5);
  ASSERT_EQ(w.seen.size(), 1u);
  EXPECT_NE(w.seen[0].find((gt / "0001.txt").string() + ": empty ground-truth file"),
            std::string::npos)
      << w.seen[0];
  EXPECT_THROW(loadKittiDataset(gt, dir.path() / "res", dir.path() / "long"), KittiParseError);
  EXPECT_EQ(loadKittiDataset(gt, dir.path() / "res", dir.path() / "long", std::nullopt, true)
                .num_frames[0],
            10);
  // A result frame beyond the sequence is an error with its line.
  test::writeText(dir.path() / "res/0000.txt", "0" + car + "100000" + car);
  expectParseError([&] { loadKittiDataset(gt, dir.path() / "res", dir.path() / "ok"); },
                   (dir.path() / "res/0000.txt").string(), 2, 1, "beyond the sequence's 5 frames");
}

TEST(SeqmapCheck, RealSeqmapsAgreeWithTheLabels) {
  SLAMMOT_REQUIRE_KITTI();
  const auto root = test::kittiDir();
  const struct {
    std::filesystem::path file;
    SeqmapLayout layout;
  } maps[] = {
      {root / "seqmaps/evaluate_tracking.seqmap.training", SeqmapLayout::kLastFrameIndex},
      {root / "seqmaps/evaluate_tracking.seqmap.val", SeqmapLayout::kFrameCount},
      {test::sourceDir() / "eval/kitti/seqmap.train-minus-val", SeqmapLayout::kLastFrameIndex}};
  for (const auto& m : maps) {
    const auto entries = readSeqmap(m.file, m.layout);
    std::vector<int> max_gt;
    for (const auto& e : entries) {
      int last = -1;
      for (const auto& r : readKittiTrackingFile(root / "label_02" / (e.sequence + ".txt"),
                                                 KittiTrackingKind::kLabels))
        last = std::max(last, r.frame);
      max_gt.push_back(last);
    }
    EXPECT_EQ(guessSeqmapLayout(readSeqmap(m.file, SeqmapLayout::kLastFrameIndex), max_gt),
              m.layout)
        << m.file;
    EXPECT_TRUE(seqmapLabelMismatches(entries, max_gt).empty()) << m.file;
  }
}

}  // namespace
}  // namespace slammot::eval
