#include <gtest/gtest.h>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/id_recovery.hpp"
#include "eval/metrics/object_errors.hpp"
#include "mot_fixtures.hpp"

namespace slammot::eval {
namespace {

using test::makeSequence;
using test::perfectSpec;
using test::Spec;

// The track sits 0.2 m ahead of object 1, which heads along +y (yaw pi/2): longitudinal 0.2,
// lateral 0; its yaw is 0.1 rad off.
TEST(ObjectErrors, LongitudinalLateralYawInTheObjectsFrame) {
  MotSequence seq = makeSequence(perfectSpec(6));
  for (auto& f : seq.frames) {
    f.gt[0].box.yaw_rad = M_PI / 2;
    f.tracks[0].box.yaw_rad = M_PI / 2 + 0.1;
    f.tracks[0].box.center_m.y() += 0.2;
  }
  computeSimilarities(seq, {});
  SequenceMatches matches;
  evaluateClearMot(seq, {}, &matches);
  const auto r = evaluateObjectErrors(seq, matches);
  ASSERT_EQ(r.objects.size(), 2u);
  const ObjectError& o = r.objects[0];
  EXPECT_EQ(o.gt_id, 1);
  EXPECT_EQ(o.track_id, 101);
  EXPECT_EQ(o.tracked_frames, 6);
  EXPECT_NEAR(o.longitudinal_rmse_m, 0.2, 1e-9);
  EXPECT_NEAR(o.lateral_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(o.yaw_rmse_rad, 0.1, 1e-9);
  EXPECT_NEAR(r.objects[1].longitudinal_rmse_m, 0.0, 1e-12);
}

TEST(ObjectErrors, MajorityTrackOnly) {
  Spec s = perfectSpec(10);
  for (int f = 7; f < 10; ++f) s.tr[f][0].first = 103;  // 7 frames 101, 3 frames 103
  const MotSequence seq = makeSequence(s);
  SequenceMatches matches;
  evaluateClearMot(seq, {}, &matches);
  const auto r = evaluateObjectErrors(seq, matches);
  EXPECT_EQ(r.objects[0].track_id, 101);
  EXPECT_EQ(r.objects[0].tracked_frames, 7);
  EXPECT_EQ(r.objects[0].gt_frames, 10);
  // The per-frame samples are those 7 frames of object 1 (plus object 2's 10), in frame order.
  int first_object = 0, last_frame = -1;
  for (const ObjectErrorSample& e : r.samples) {
    EXPECT_GE(e.frame, last_frame);
    last_frame = e.frame;
    if (e.gt_id == 1) {
      ++first_object;
      EXPECT_EQ(e.track_id, 101);
      EXPECT_LT(e.frame, 7);
    }
  }
  EXPECT_EQ(first_object, 7);
  EXPECT_EQ(r.samples.size(), 17u);
}

// Object 1 undetected in frames 3-4 (k = 2) and 7 (k = 1). The tracker coasts through the first
// gap with the same id and re-appears with a new id after the second.
TEST(IdRecovery, RatePerGapLength) {
  Spec s = perfectSpec(10);
  for (int f = 8; f < 10; ++f) s.tr[f][0].first = 105;
  s.tr[7].erase(s.tr[7].begin());
  const MotSequence seq = makeSequence(s);
  SequenceMatches matches;
  evaluateClearMot(seq, {}, &matches);
  const auto r = evaluateIdRecovery(seq, matches, {{1, {3, 4, 7}}});
  ASSERT_EQ(r.by_gap.size(), 2u);
  EXPECT_EQ(r.by_gap.at(2).gaps, 1);
  EXPECT_DOUBLE_EQ(r.by_gap.at(2).rate(), 1.0);
  EXPECT_EQ(r.by_gap.at(1).gaps, 1);
  EXPECT_DOUBLE_EQ(r.by_gap.at(1).rate(), 0.0);
  EXPECT_EQ(r.total.gaps, 2);
  EXPECT_EQ(r.total.recovered, 1);
}

TEST(IdRecovery, GapsAtTheEdgesAreNotJudged) {
  const MotSequence seq = makeSequence(perfectSpec(5));
  SequenceMatches matches;
  evaluateClearMot(seq, {}, &matches);
  const auto r = evaluateIdRecovery(seq, matches, {{1, {0, 1}}, {2, {3, 4}}});
  EXPECT_EQ(r.total.gaps, 0);
}

TEST(IdRecovery, AGapEndingOnAnIgnoredObjectIsNotJudged) {
  MotSequence seq = makeSequence(perfectSpec(8));
  for (auto& g : seq.frames[5].gt)
    if (g.id == 1) g.ignored = true;  // e.g. 3 points after the gap
  SequenceMatches matches;
  evaluateClearMot(seq, {}, &matches);
  EXPECT_EQ(evaluateIdRecovery(seq, matches, {{1, {3, 4}}}).total.gaps, 0);
  EXPECT_EQ(evaluateIdRecovery(seq, matches, {{1, {2, 3}}}).total.gaps, 1);
}

}  // namespace
}  // namespace slammot::eval
