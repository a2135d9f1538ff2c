// Visible fraction against hand-built occlusion cases.

#include <algorithm>

#include <gtest/gtest.h>

#include "sim/lidar/visibility.hpp"
#include "slammot/core/ground_truth.hpp"
#include "test_boxes.hpp"

namespace slammot::sim {
namespace {

using test::makeBox;

struct Cast {
  ScanResult scan;
  std::vector<ObjectVisibility> vis;
};

Cast cast(const std::vector<Box3>& boxes, StaticWorld world = {}) {
  Scene scene(world);
  std::vector<SceneObject> objects;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    objects.push_back({static_cast<int>(i), boxes[i], boxes[i]});
  scene.setObjects(objects);
  LidarConfig c = hdl64eConfig();
  c.range_noise_sigma_m = 0.0;
  c.dropout_probability = 0.0;
  c.weak_dropout_probability = 0.0;
  const LidarScanner scanner(c);
  Cast out;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = 1.73;
  scanner.scan(scene, T, T, 5, out.scan);
  out.vis = computeVisibility(scene, scanner, out.scan);
  for (std::size_t i = 0; i < boxes.size(); ++i)  // the column pre-filter loses no hit
    EXPECT_EQ(out.vis[i].rays_hit,
              std::count(out.scan.ray_hit.begin(), out.scan.ray_hit.end(), static_cast<int>(i)));
  return out;
}

TEST(Visibility, LoneBoxIsFullyVisible) {
  const Cast c = cast({makeBox(15, 0, 0.75, 4.5, 1.8, 1.5)});
  ASSERT_EQ(c.vis.size(), 1u);
  EXPECT_GT(c.vis[0].rays_hit, 200);
  EXPECT_EQ(c.vis[0].rays_hit, c.vis[0].rays_unoccluded);
  EXPECT_DOUBLE_EQ(c.vis[0].visible_fraction, 1.0);
}

TEST(Visibility, BoxBehindABiggerBoxGetsNoPointsAndFractionZero) {
  // A 4 m tall, 6 m wide wall-like truck at 10 m hides a car at 20 m completely.
  const Cast c = cast({makeBox(10, 0, 2.0, 2.5, 6.0, 4.0), makeBox(20, 0, 0.75, 4.5, 1.8, 1.5)});
  EXPECT_EQ(c.vis[1].rays_hit, 0);
  EXPECT_GT(c.vis[1].rays_unoccluded, 100);
  EXPECT_DOUBLE_EQ(c.vis[1].visible_fraction, 0.0);
  for (std::int32_t h : c.scan.hit_id) EXPECT_NE(h, 1);
  EXPECT_DOUBLE_EQ(c.vis[0].visible_fraction, 1.0);
}

TEST(Visibility, HalfHiddenBoxIsAboutHalfVisible) {
  // Car broadside at 20 m spanning y in [-2.25, 2.25]; a tall occluder at 10 m covers y >= 0 of it.
  const Box3 car = makeBox(20, 0, 0.75, 1.8, 4.5, 1.5);
  const Box3 occluder = makeBox(10, 2.0, 2.0, 0.5, 4.0, 4.0);  // y in [0, 4] at x = 10
  const Cast c = cast({occluder, car});
  EXPECT_NEAR(c.vis[1].visible_fraction, 0.5, 0.06);
  EXPECT_GT(c.vis[1].rays_hit, 50);
}

TEST(Visibility, StaticGeometryStillOccludesTheUnoccludedCount) {
  // A building hides the car: removing the other objects does not bring it back, and there are
  // no other objects, so the fraction is undefined -> 0 rays would reach it, fraction 0.
  StaticWorld world;
  Building wall;
  wall.footprint_m = {{9, -5}, {10, -5}, {10, 5}, {9, 5}};
  wall.height_m = 10;
  world.buildings.push_back(wall);
  const Cast c = cast({makeBox(20, 0, 0.75, 4.5, 1.8, 1.5)}, world);
  EXPECT_EQ(c.vis[0].rays_hit, 0);
  EXPECT_EQ(c.vis[0].rays_unoccluded, 0);
  EXPECT_DOUBLE_EQ(c.vis[0].visible_fraction, 0.0);
  bool building_hit = false;
  for (std::int32_t h : c.scan.hit_id) building_hit |= h == kHitBuilding;
  EXPECT_TRUE(building_hit);
}

}  // namespace
}  // namespace slammot::sim
