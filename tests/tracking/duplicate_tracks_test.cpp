// Duplicate confirmed tracks: the established track keeps its identity and, when it only coasted,
// takes over the other's state; neighbours that touch, other classes, tentative tracks and the
// baselines' off switch are left alone.

#include <gtest/gtest.h>

#include "slammot/tracking/duplicate_tracks.hpp"

namespace slammot {
namespace {

Track trackAt(int id, double x_m, double y_m, ObjectClass cls = ObjectClass::kPedestrian) {
  Track t;
  t.id = id;
  t.cls = cls;
  t.size_m =
      cls == ObjectClass::kCar ? Eigen::Vector3d(4.5, 1.8, 1.6) : Eigen::Vector3d(0.8, 0.6, 1.7);
  t.confirmed = true;
  t.velocity_initialised = true;
  t.hits = 10;
  ObjectNode n;
  n.pose = {x_m, y_m, 0.9, 0.0};
  t.nodes.push_back(n);
  return t;
}

TEST(DuplicateTracks, CoastingEstablishedTrackTakesOverTheUpdatedOnesState) {
  const TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  std::vector<Track> tracks{trackAt(1, 10.0, 0.0), trackAt(2, 10.1, 0.05)};
  tracks[0].misses = 3;  // occluded, coasting; the young duplicate took the detection
  tracks[0].hits = 50;
  tracks[1].hits = 4;
  tracks[1].last_update_stamp_s = 7.5;
  const auto gone = mergeDuplicateTracks(c, tracks);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], 1u) << "the established identity stays";
  EXPECT_EQ(tracks[0].misses, 0);
  EXPECT_EQ(tracks[0].hits, 54);
  EXPECT_DOUBLE_EQ(tracks[0].current().pose[0], 10.1) << "at the detection's state";
  EXPECT_DOUBLE_EQ(tracks[0].last_update_stamp_s, 7.5);
}

TEST(DuplicateTracks, UpdatedEstablishedTrackKeepsItsOwnState) {
  const TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  std::vector<Track> tracks{trackAt(1, 10.0, 0.0), trackAt(2, 10.1, 0.0)};
  tracks[1].hits = 3;
  tracks[1].misses = 1;
  const auto gone = mergeDuplicateTracks(c, tracks);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], 1u);
  EXPECT_DOUBLE_EQ(tracks[0].current().pose[0], 10.0);
  EXPECT_EQ(tracks[0].hits, 13);
}

TEST(DuplicateTracks, NeighboursOtherClassesTentativeAndOffAreKept) {
  const TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  // Two pedestrians walking shoulder to shoulder (0.6 m apart): boxes touch, IoU ~0.
  std::vector<Track> side_by_side{trackAt(1, 10.0, 0.0), trackAt(2, 10.0, 0.6)};
  EXPECT_TRUE(mergeDuplicateTracks(c, side_by_side).empty());
  std::vector<Track> classes{trackAt(1, 10.0, 0.0), trackAt(2, 10.0, 0.0, ObjectClass::kCar)};
  EXPECT_TRUE(mergeDuplicateTracks(c, classes).empty());
  std::vector<Track> cars{trackAt(1, 10.0, 0.0, ObjectClass::kCar),
                          trackAt(2, 10.1, 0.0, ObjectClass::kCar)};
  EXPECT_TRUE(mergeDuplicateTracks(c, cars).empty()) << "off for cars by default";
  std::vector<Track> tentative{trackAt(1, 10.0, 0.0), trackAt(2, 10.05, 0.0)};
  tentative[1].confirmed = false;
  EXPECT_TRUE(mergeDuplicateTracks(c, tentative).empty());
  std::vector<Track> same{trackAt(1, 10.0, 0.0), trackAt(2, 10.05, 0.0)};
  for (TrackerMethod m : {TrackerMethod::kFg3dmot, TrackerMethod::kAb3dmot}) {
    std::vector<Track> copy = same;
    EXPECT_TRUE(mergeDuplicateTracks(trackerConfigFor(m), copy).empty()) << "off as published";
  }
  EXPECT_EQ(mergeDuplicateTracks(c, same).size(), 1u);
}

}  // namespace
}  // namespace slammot
