// Duplicate confirmed tracks: the pair's rule (updated beats coasting, then hits, then age), the
// class and confirmation conditions, neighbours that touch, and the off switch of the baselines.

#include <gtest/gtest.h>

#include "slammot/tracking/duplicate_tracks.hpp"

namespace slammot {
namespace {

Track trackAt(int id, double x_m, double y_m, ObjectClass cls = ObjectClass::kPedestrian) {
  Track t;
  t.id = id;
  t.cls = cls;
  t.size_m = cls == ObjectClass::kCar ? Eigen::Vector3d(4.5, 1.8, 1.6) : Eigen::Vector3d(0.8, 0.6, 1.7);
  t.confirmed = true;
  t.hits = 10;
  ObjectNode n;
  n.pose = {x_m, y_m, 0.9, 0.0};
  t.nodes.push_back(n);
  return t;
}

TEST(DuplicateTracks, CoastingTrackYieldsToTheUpdatedOne) {
  TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  std::vector<Track> tracks{trackAt(1, 10.0, 0.0), trackAt(2, 10.1, 0.05)};
  tracks[0].misses = 1;  // the older track coasts, the younger took the detection
  tracks[0].hits = 50;
  const auto gone = duplicateTracks(c, tracks);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], 0u);
}

TEST(DuplicateTracks, BothUpdatedTheOneWithFewerHitsYields) {
  TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  std::vector<Track> tracks{trackAt(1, 10.0, 0.0), trackAt(2, 10.1, 0.0)};
  tracks[1].hits = 3;
  const auto gone = duplicateTracks(c, tracks);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], 1u);
}

TEST(DuplicateTracks, NeighboursOtherClassesTentativeAndOffAreKept) {
  TrackerConfig c = trackerConfigFor(TrackerMethod::kConf);
  // Two pedestrians walking shoulder to shoulder (0.6 m apart): boxes touch, IoU ~0.
  std::vector<Track> side_by_side{trackAt(1, 10.0, 0.0), trackAt(2, 10.0, 0.6)};
  EXPECT_TRUE(duplicateTracks(c, side_by_side).empty());
  std::vector<Track> classes{trackAt(1, 10.0, 0.0), trackAt(2, 10.0, 0.0, ObjectClass::kCar)};
  EXPECT_TRUE(duplicateTracks(c, classes).empty());
  std::vector<Track> tentative{trackAt(1, 10.0, 0.0), trackAt(2, 10.05, 0.0)};
  tentative[1].confirmed = false;
  EXPECT_TRUE(duplicateTracks(c, tentative).empty());
  std::vector<Track> same{trackAt(1, 10.0, 0.0), trackAt(2, 10.05, 0.0)};
  EXPECT_EQ(duplicateTracks(c, same).size(), 1u);
  for (TrackerMethod m : {TrackerMethod::kFg3dmot, TrackerMethod::kAb3dmot})
    EXPECT_TRUE(duplicateTracks(trackerConfigFor(m), same).empty()) << "off as published";
}

}  // namespace
}  // namespace slammot
