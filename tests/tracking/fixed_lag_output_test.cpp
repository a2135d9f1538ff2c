// The lagged output: a track confirmed within the lag is reported from its first frame, a coast
// that ends the track is not reported, a bridged coast is, and lag 0 is the online output.

#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "slammot/tracking/factor_graph_tracker.hpp"
#include "slammot/tracking/fixed_lag_output.hpp"

namespace slammot {
namespace {

TrackOutput box(int id, bool updated) {
  TrackOutput t;
  t.id = id;
  t.updated = updated;
  return t;
}

using Tracks = std::vector<TrackOutput>;

struct Step {
  Tracks reported;
  Tracks unreported;
};

/// Pushes every step, flushes, and returns the final frames as id lists (checking the order).
std::vector<std::vector<int>> run(int lag, const std::vector<Step>& steps) {
  FixedLagOutput out(lag);
  std::vector<std::vector<int>> ids;
  auto take = [&](std::vector<FixedLagOutput::FinalFrame> frames) {
    for (auto& [index, tracks] : frames) {
      EXPECT_EQ(index, ids.size()) << "frames come out in order, each once";
      ids.emplace_back();
      for (const TrackOutput& t : tracks) ids.back().push_back(t.id);
    }
  };
  for (const Step& s : steps) take(out.push(s.reported, s.unreported));
  take(out.flush());
  EXPECT_EQ(ids.size(), steps.size());
  return ids;
}

// Track 1 is tentative in frames 0-1 and reported from frame 2; track 2 is reported, coasts in
// frames 1-2 and is gone in frame 3; track 3 coasts in frame 1 and takes a detection in frame 2.
const std::vector<Step> kSteps{
    {{box(2, true), box(3, true)}, {box(1, true)}},
    {{box(2, false), box(3, false)}, {box(1, true)}},
    {{box(1, true), box(2, false), box(3, true)}, {}},
    {{box(1, true), box(3, true)}, {}},
};

TEST(FixedLagOutput, LagZeroIsTheOnlineOutput) {
  const auto ids = run(0, kSteps);
  EXPECT_EQ(ids, (std::vector<std::vector<int>>{{2, 3}, {2, 3}, {1, 2, 3}, {1, 3}}));
}

TEST(FixedLagOutput, ConfirmedTrackIsReportedFromItsFirstFrameWithinTheLag) {
  EXPECT_EQ(run(2, kSteps)[0], (std::vector<int>{2, 3, 1}));
  EXPECT_EQ(run(1, kSteps)[0], (std::vector<int>{2, 3})) << "frame 2 is past a lag of 1";
  EXPECT_EQ(run(1, kSteps)[1], (std::vector<int>{2, 3, 1})) << "2 still reported in frame 2";
  EXPECT_EQ(run(1, kSteps)[2], (std::vector<int>{1, 3})) << "2 dies coasting in frame 3";
}

TEST(FixedLagOutput, CoastThatEndsTheTrackIsDroppedAndABridgedOneKept) {
  const auto ids = run(3, kSteps);
  EXPECT_EQ(ids[1], (std::vector<int>{3, 1})) << "3 bridges its gap, 2 dies coasting";
  EXPECT_EQ(ids[2], (std::vector<int>{1, 3}));
}

TEST(FixedLagOutput, CoastUndecidedWithinTheLagKeptWhileReportedDroppedOnceLetGo) {
  // Track 5 coasts from frame 1; in frame 3 the report rule lets it go (alive, unreported).
  const std::vector<Step> steps{
      {{box(5, true)}, {}}, {{box(5, false)}, {}}, {{box(5, false)}, {}}, {{}, {box(5, false)}}};
  EXPECT_EQ(run(1, steps)[1], (std::vector<int>{5})) << "still reported at the lag's end";
  EXPECT_TRUE(run(2, steps)[1].empty()) << "let go within the lag";
  EXPECT_EQ(run(5, steps)[3], (std::vector<int>{})) << "unreported and never reported again";
}

TEST(FixedLagOutput, TentativeTrackThatDiesIsNeverReported) {
  const std::vector<Step> steps{{{}, {box(7, true)}}, {{}, {box(7, true)}}, {{}, {}}, {{}, {}}};
  for (const auto& frame : run(3, steps)) EXPECT_TRUE(frame.empty());
}

TEST(FixedLagOutput, PendingFramesTakeTheWindowsLaterEstimates) {
  for (const int lag : {0, 2}) {
    FixedLagOutput out(lag);
    std::vector<FixedLagOutput::FinalFrame> done;
    auto take = [&](std::vector<FixedLagOutput::FinalFrame> f) {
      for (auto& x : f) done.push_back(std::move(x));
    };
    take(out.push({box(1, true)}, {}));
    TrackRevision r;
    r.id = 1;
    r.frames_ago = 1;
    r.box_world.center_m.x() = 4.0;
    take(out.push({box(1, true)}, {}, {r}));
    r.box_world.center_m.x() = 5.0;  // the next frame's window revises frame 0 again
    r.frames_ago = 2;
    take(out.push({box(1, true)}, {}, {r}));
    take(out.flush());
    ASSERT_EQ(done.size(), 3u);
    ASSERT_EQ(done[0].second.size(), 1u);
    EXPECT_DOUBLE_EQ(done[0].second[0].box_world.center_m.x(), lag == 0 ? 0.0 : 5.0) << lag;
    EXPECT_DOUBLE_EQ(done[1].second[0].box_world.center_m.x(), 0.0) << "not revised";
  }
}

TEST(FixedLagOutput, RevisionsCountProcessedFramesNotFrameIndices) {
  Track t;
  t.id = 9;
  for (const int index : {0, 5, 7}) {  // the caller skipped frames
    ObjectNode n;
    n.frame_index = index;
    n.pose = {static_cast<double>(index), 0.0, 0.0, 0.0};
    t.nodes.push_back(n);
  }
  std::vector<TrackRevision> r;
  appendRevisions(t, r);
  ASSERT_EQ(r.size(), 2u) << "the current node is not a revision";
  EXPECT_EQ(r[0].frames_ago, 2);
  EXPECT_DOUBLE_EQ(r[0].box_world.center_m.x(), 0.0);
  EXPECT_EQ(r[1].frames_ago, 1);
  EXPECT_DOUBLE_EQ(r[1].box_world.center_m.x(), 5.0);
}

TEST(FixedLagOutput, NegativeLagIsRejected) {
  EXPECT_THROW(FixedLagOutput(-1), std::invalid_argument);
}

}  // namespace
}  // namespace slammot
