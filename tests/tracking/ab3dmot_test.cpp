// AB3DMOT baseline: its birth (min_hits, first-frames rule) and death (max_age) rules, IoU gate.

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "slammot/tracking/tracker.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

std::vector<std::vector<TrackOutput>> runAb(const std::vector<test::SyntheticTarget>& targets,
                                            int frames) {
  Tracker tracker(trackerConfigFor(TrackerMethod::kAb3dmot));
  std::mt19937 rng(5);
  std::vector<std::vector<TrackOutput>> out;
  for (int k = 0; k < frames; ++k) {
    out.push_back(
        tracker.update(test::detectTargets(targets, k, 0.1, Eigen::Isometry3d::Identity(), rng),
                       Eigen::Isometry3d::Identity(), 0.1 * k));
  }
  return out;
}

TEST(Ab3dmot, FollowsTwoTargetsWithStableIds) {
  test::SyntheticTarget a{[](double t) { return test::carBox(5.0 * t, 10.0, 0.0); }};
  test::SyntheticTarget b{[](double t) { return test::carBox(20.0 - 5.0 * t, 14.0, M_PI); }};
  const auto out = runAb({a, b}, 30);
  std::set<int> ids;
  for (int k = 0; k < 30; ++k) {
    ASSERT_EQ(out[k].size(), 2u) << k;  // first frames reported too (frame_count <= min_hits)
    for (const auto& o : out[k]) ids.insert(o.id);
  }
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_NEAR(out[29][0].speed_mps, 5.0, 0.5);
}

TEST(Ab3dmot, OneMissSurvivesTwoMissesEndTheTrack) {
  test::SyntheticTarget one{[](double t) { return test::carBox(3.0 * t, 10.0, 0.0); }};
  one.visible = [](int k) { return k != 10; };
  const auto o1 = runAb({one}, 20);
  ASSERT_EQ(o1[10].size(), 1u);
  EXPECT_FALSE(o1[10][0].updated);
  EXPECT_EQ(o1[9][0].id, o1[11][0].id);

  test::SyntheticTarget two{[](double t) { return test::carBox(3.0 * t, 10.0, 0.0); }};
  two.visible = [](int k) { return k != 10 && k != 11; };
  const auto o2 = runAb({two}, 20);
  EXPECT_TRUE(o2[11].empty());
  EXPECT_TRUE(o2[12].empty());  // reborn, not yet min_hits
  ASSERT_EQ(o2[14].size(), 1u);
  EXPECT_NE(o2[9][0].id, o2[14][0].id);
}

TEST(Ab3dmot, DetectionsWithoutOverlapDoNotAssociate) {
  // The target jumps 6 m sideways: no 3D overlap with the prediction, a new track starts.
  test::SyntheticTarget a{
      [](double t) { return test::carBox(2.0 * t, t < 1.0 ? 10.0 : 16.0, 0.0); }};
  const auto out = runAb({a}, 20);
  ASSERT_FALSE(out[9].empty());
  ASSERT_FALSE(out[19].empty());
  EXPECT_NE(out[9][0].id, out[19][0].id);
}

}  // namespace
}  // namespace slammot
