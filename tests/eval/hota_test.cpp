#include <gtest/gtest.h>

#include "eval/metrics/hota.hpp"
#include "mot_fixtures.hpp"

namespace slammot::eval {
namespace {

using test::makeSequence;
using test::perfectSpec;
using test::Spec;

TEST(Hota, PerfectTrackerIsOne) {
  const auto r = evaluateHota(makeSequence(perfectSpec(10)));
  EXPECT_NEAR(r.hota_mean, 1.0, 1e-12);
  EXPECT_NEAR(r.deta_mean, 1.0, 1e-12);
  EXPECT_NEAR(r.assa_mean, 1.0, 1e-12);
  EXPECT_NEAR(r.loca_mean, 1.0, 1e-12);
  const auto id = evaluateIdentity(makeSequence(perfectSpec(10)));
  EXPECT_DOUBLE_EQ(id.idf1, 1.0);
}

TEST(Hota, AlphaGridIsTrackEvals) {
  EXPECT_DOUBLE_EQ(hotaAlpha(0), 0.05);
  EXPECT_NEAR(hotaAlpha(18), 0.95, 1e-12);
}

// Object 1 followed by track 101 for 5 frames, then by 103 for 5: DetA 1, AssA = (10*0.5 +
// 10*1)/20 over every alpha, IDF1 = (5 + 10) / 20.
TEST(Hota, IdSwitchHalvesAssociationOfThatObject) {
  Spec s = perfectSpec(10);
  for (int f = 5; f < 10; ++f) s.tr[f][0].first = 103;
  const MotSequence seq = makeSequence(s);
  const auto r = evaluateHota(seq);
  EXPECT_NEAR(r.deta_mean, 1.0, 1e-12);
  EXPECT_NEAR(r.assa_mean, 0.75, 1e-12);
  EXPECT_NEAR(r.hota_mean, std::sqrt(0.75), 1e-12);
  const auto id = evaluateIdentity(seq);
  EXPECT_EQ(id.idtp, 15);
  EXPECT_NEAR(id.idf1, 15.0 / 20.0, 1e-12);
}

TEST(Hota, AllFalsePositivesScoreZero) {
  Spec s = perfectSpec(4);
  for (auto& f : s.tr)
    for (auto& t : f) t.second += 5.0;
  const auto r = evaluateHota(makeSequence(s));
  EXPECT_DOUBLE_EQ(r.hota_mean, 0.0);
  EXPECT_DOUBLE_EQ(r.detpr_mean, 0.0);
}

TEST(Hota, AllMissedScoresZero) {
  Spec s = perfectSpec(4);
  s.tr.assign(4, {});
  const auto r = evaluateHota(makeSequence(s));
  EXPECT_DOUBLE_EQ(r.hota_mean, 0.0);
  EXPECT_DOUBLE_EQ(r.fn[0], 8.0);
}

// A half-overlapping box (IoU 1/3) counts for alpha <= 1/3 only.
TEST(Hota, LocalisationSetsTheAlphaCutoff) {
  Spec s;
  s.gt = {{{1, 0.0}}};
  s.tr = {{{101, 0.5}}};
  const auto r = evaluateHota(makeSequence(s));
  for (int a = 0; a < kHotaAlphas; ++a)
    EXPECT_DOUBLE_EQ(r.tp[a], hotaAlpha(a) <= 1.0 / 3.0 ? 1.0 : 0.0) << "alpha " << hotaAlpha(a);
}

TEST(Hota, IgnoredObjectsAreRemovedFirst) {
  MotSequence seq = makeSequence(perfectSpec(5));
  for (auto& f : seq.frames) f.gt[1].ignored = true;
  const auto r = evaluateHota(seq);
  EXPECT_NEAR(r.hota_mean, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tp[0], 5.0);
}

TEST(Hota, CombineWeightsAssociationByTp) {
  Spec s = perfectSpec(10);
  for (int f = 5; f < 10; ++f) s.tr[f][0].first = 103;
  const auto a = evaluateHota(makeSequence(perfectSpec(10)));
  const auto b = evaluateHota(makeSequence(s));
  const auto c = combineHota({a, b});
  EXPECT_NEAR(c.assa_mean, (20 * 1.0 + 20 * 0.75) / 40.0, 1e-12);
  EXPECT_NEAR(c.deta_mean, 1.0, 1e-12);
}

}  // namespace
}  // namespace slammot::eval
