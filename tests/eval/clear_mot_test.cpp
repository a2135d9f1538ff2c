#include <gtest/gtest.h>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/recall_sweep.hpp"
#include "mot_fixtures.hpp"

namespace slammot::eval {
namespace {

using test::makeSequence;
using test::perfectSpec;
using test::Spec;

ClearMotConfig config(ClearMotProtocol p) {
  ClearMotConfig c;
  c.protocol = p;
  c.threshold = 0.5;
  return c;
}

class ClearMotBoth : public ::testing::TestWithParam<ClearMotProtocol> {};

TEST_P(ClearMotBoth, PerfectTracker) {
  const auto r = evaluateClearMot(makeSequence(perfectSpec(10)), config(GetParam()));
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
  EXPECT_NEAR(r.motp, 1.0, 1e-12);
  EXPECT_EQ(r.tp, 20);
  EXPECT_EQ(r.fp + r.fn + r.idsw + r.frag, 0);
  EXPECT_EQ(r.mt, 2);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
}

TEST_P(ClearMotBoth, OneIdSwitch) {
  Spec s = perfectSpec(10);
  for (int f = 5; f < 10; ++f) s.tr[f][0].first = 103;  // object 1 gets a new track at frame 5
  const auto r = evaluateClearMot(makeSequence(s), config(GetParam()));
  EXPECT_EQ(r.idsw, 1);
  // The devkit counts every change of the matched id as a fragmentation too; TrackEval only a
  // resumption after a frame without a match.
  EXPECT_EQ(r.frag, GetParam() == ClearMotProtocol::kKittiDevkit ? 1 : 0);
  EXPECT_EQ(r.tp, 20);
  EXPECT_NEAR(r.mota, 1.0 - 1.0 / 20.0, 1e-12);
}

TEST_P(ClearMotBoth, OneFragmentation) {
  Spec s = perfectSpec(10);
  for (int f = 3; f < 6; ++f) s.tr[f].erase(s.tr[f].begin());  // object 1 missed at 3..5
  const auto r = evaluateClearMot(makeSequence(s), config(GetParam()));
  EXPECT_EQ(r.fn, 3);
  EXPECT_EQ(r.frag, 1);
  EXPECT_EQ(r.idsw, 0);
  EXPECT_NEAR(r.mota, 1.0 - 3.0 / 20.0, 1e-12);
  EXPECT_NEAR(r.recall, 17.0 / 20.0, 1e-12);
}

TEST_P(ClearMotBoth, AllMissed) {
  Spec s = perfectSpec(4);
  s.tr.assign(4, {});
  const auto r = evaluateClearMot(makeSequence(s), config(GetParam()));
  EXPECT_EQ(r.fn, 8);
  EXPECT_EQ(r.tp, 0);
  EXPECT_DOUBLE_EQ(r.mota, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_EQ(r.ml, 2);
}

TEST_P(ClearMotBoth, AllFalsePositives) {
  Spec s = perfectSpec(4);
  for (auto& f : s.tr)
    for (auto& t : f) t.second += 5.0;  // nowhere near any object
  const auto r = evaluateClearMot(makeSequence(s), config(GetParam()));
  EXPECT_EQ(r.fp, 8);
  EXPECT_EQ(r.fn, 8);
  EXPECT_DOUBLE_EQ(r.mota, -1.0);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
}

TEST_P(ClearMotBoth, SwapOfTwoIds) {
  Spec s = perfectSpec(10);
  for (int f = 5; f < 10; ++f) std::swap(s.tr[f][0].first, s.tr[f][1].first);
  const auto r = evaluateClearMot(makeSequence(s), config(GetParam()));
  EXPECT_EQ(r.idsw, 2);
  EXPECT_NEAR(r.mota, 1.0 - 2.0 / 20.0, 1e-12);
}

TEST_P(ClearMotBoth, IgnoredGtIsNeitherMissNorFalsePositive) {
  MotSequence seq = makeSequence(perfectSpec(4));
  for (auto& f : seq.frames) f.gt[1].ignored = true;  // e.g. too few points / DontCare
  seq.frames[2].tracks.pop_back();                    // its track vanishes in frame 2
  computeSimilarities(seq, {});
  const auto r = evaluateClearMot(seq, config(GetParam()));
  EXPECT_EQ(r.fn, 0);
  EXPECT_EQ(r.fp, 0);
  EXPECT_EQ(r.num_gt, 4);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
}

TEST_P(ClearMotBoth, UnmatchedIgnorableTrackIsDropped) {
  Spec s = perfectSpec(3);
  for (auto& f : s.tr) f.push_back({200, 30.0});  // box in a DontCare region
  MotSequence seq = makeSequence(s);
  for (auto& f : seq.frames) f.tracks.back().ignorable = true;
  const auto r = evaluateClearMot(seq, config(GetParam()));
  EXPECT_EQ(r.fp, 0);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Protocols, ClearMotBoth,
                         ::testing::Values(ClearMotProtocol::kKittiDevkit,
                                           ClearMotProtocol::kTrackEval));

// Two tracks on one object: TrackEval keeps the previous match even when the other track overlaps
// more; the devkit re-matches on overlap alone and so switches.
TEST(ClearMot, KeepsPreviousMatchOnlyInTrackEval) {
  Spec s;
  s.gt = {{{1, 0.0}}, {{1, 0.0}}};
  s.tr = {{{101, 0.0}, {102, 0.8}}, {{101, 0.3}, {102, 0.1}}};
  const MotSequence seq = makeSequence(s);
  EXPECT_EQ(evaluateClearMot(seq, config(ClearMotProtocol::kTrackEval)).idsw, 0);
  EXPECT_EQ(evaluateClearMot(seq, config(ClearMotProtocol::kKittiDevkit)).idsw, 1);
}

TEST(ClearMot, CombineSumsCounts) {
  const auto a =
      evaluateClearMot(makeSequence(perfectSpec(3)), config(ClearMotProtocol::kTrackEval));
  Spec s = perfectSpec(3);
  s.tr.assign(3, {});
  const auto b = evaluateClearMot(makeSequence(s), config(ClearMotProtocol::kTrackEval));
  const auto c = combineClearMot({a, b});
  EXPECT_EQ(c.tp, 6);
  EXPECT_EQ(c.fn, 6);
  EXPECT_DOUBLE_EQ(c.mota, 0.5);
}

TEST(ClearMot, RejectsDuplicateIdsAndMissingSimilarity) {
  MotSequence seq = makeSequence(perfectSpec(2));
  seq.frames[1].tracks[1].id = 101;
  EXPECT_THROW(evaluateClearMot(seq, {}), std::invalid_argument);
  MotSequence raw;
  raw.frames.resize(1);
  raw.frames[0].gt.push_back({1, test::boxAt(0), false});
  EXPECT_THROW(evaluateClearMot(raw, {}), std::invalid_argument);
}

TEST(RecallSweep, ThresholdsStepThroughRecall) {
  std::vector<double> thr, rec;
  std::vector<double> scores;
  for (int i = 0; i < 80; ++i) scores.push_back(i);
  recallThresholds(scores, 80, 41, thr, rec);
  ASSERT_EQ(thr.size(), 40u);
  EXPECT_NEAR(rec.front(), 0.025, 1e-12);
  EXPECT_NEAR(rec.back(), 1.0, 1e-9);
  EXPECT_GT(thr.front(), thr.back());
}

// AB3DMOT's grid drops its first point (recall 0) and, for a tracker whose every score is a TP,
// never reaches recall 1: 39 of the 40 points exist, each with sMOTA = MOTP = 1.
TEST(RecallSweep, PerfectTrackerScores39Of40Points) {
  RecallSweepConfig cfg;
  cfg.clear = config(ClearMotProtocol::kKittiDevkit);
  MotSequence seq = makeSequence(perfectSpec(20));
  for (auto& f : seq.frames) f.tracks[1].score = 0.5;  // two score levels
  const auto r = evaluateRecallSweep({seq}, cfg);
  EXPECT_EQ(r.points.size(), 39u);
  EXPECT_NEAR(r.samota, 39.0 / 40.0, 1e-12);
  EXPECT_NEAR(r.amotp, 39.0 / 40.0, 1e-9);
  EXPECT_NEAR(r.best.mota, 1.0, 1e-12);
  EXPECT_NEAR(r.best_threshold, 0.5, 1e-12);
}

}  // namespace
}  // namespace slammot::eval
