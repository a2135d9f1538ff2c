// The hash table, the local map's nearest-neighbour search and the downsampler against brute force.

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "slammot/odometry/static_map.hpp"
#include "slammot/odometry/voxel_downsample.hpp"
#include "slammot/odometry/voxel_hash_map.hpp"
#include "slammot/odometry/voxel_index_table.hpp"

namespace slammot {
namespace {

TEST(VoxelIndexTable, MatchesUnorderedMapUnderInsertAndErase) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-40, 40);
  VoxelIndexTable table(8);
  std::unordered_map<std::uint64_t, int> ref;
  for (int step = 0; step < 40000; ++step) {
    const std::uint64_t key = packVoxelKey(coord(rng), coord(rng), coord(rng) / 10);
    if (rng() % 3 == 0) {
      table.erase(key);
      ref.erase(key);
    } else {
      bool inserted = false;
      const int v = table.findOrInsert(key, step, &inserted);
      const auto it = ref.find(key);
      EXPECT_EQ(inserted, it == ref.end());
      if (it == ref.end()) ref[key] = step;
      EXPECT_EQ(v, ref[key]);
    }
  }
  EXPECT_EQ(table.size(), ref.size());
  for (const auto& [key, value] : ref) EXPECT_EQ(table.find(key), value);
  EXPECT_EQ(table.find(packVoxelKey(1000, 1000, 1000)), VoxelIndexTable::kAbsent);
  table.clear();
  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(table.find(ref.begin()->first), VoxelIndexTable::kAbsent);
}

TEST(VoxelIndexTable, KeysOfNegativeAndPositiveCoordinatesDiffer) {
  EXPECT_NE(packVoxelKey(-1, 0, 0), packVoxelKey(1, 0, 0));
  EXPECT_NE(packVoxelKey(0, -1, 0), packVoxelKey(0, 0, -1));
  EXPECT_EQ(voxelCoord(-0.1f, 1.0f), -1);
  EXPECT_EQ(voxelCoord(0.1f, 1.0f), 0);
}

std::vector<Eigen::Vector3f> randomPoints(int n, float extent, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

TEST(VoxelHashMap, NearestMatchesBruteForceWithinVoxelRadius) {
  VoxelHashMap map(1.0, 255, 0.0);
  const auto pts = randomPoints(3000, 8.0f, 1);
  map.addPoints(pts);
  EXPECT_EQ(map.numPoints(), pts.size());
  const auto queries = randomPoints(500, 9.0f, 2);
  for (const float radius : {0.3f, 0.7f, 1.0f}) {
    for (const auto& q : queries) {
      float best = radius * radius;
      int best_i = -1;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const float d = (pts[i] - q).squaredNorm();
        if (d < best) best = d, best_i = static_cast<int>(i);
      }
      MapNeighbor nb;
      const bool found = map.nearest(q, radius, &nb);
      ASSERT_EQ(found, best_i >= 0);
      if (found) {
        EXPECT_FLOAT_EQ(nb.squared_distance, best);
        EXPECT_TRUE(nb.point.isApprox(pts[static_cast<std::size_t>(best_i)]));
        ASSERT_NE(nb.plane, nullptr);
      }
    }
  }
}

TEST(VoxelHashMap, CapsPointsPerVoxelAndRemovesFarVoxels) {
  VoxelHashMap map(1.0, 5, 0.0);
  std::vector<Eigen::Vector3f> same_voxel(20, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  map.addPoints(same_voxel);
  EXPECT_EQ(map.numPoints(), 5u);
  map.addPoints({Eigen::Vector3f(50.5f, 0.5f, 0.5f), Eigen::Vector3f(NAN, 0.0f, 0.0f)});
  EXPECT_EQ(map.numVoxels(), 2u);
  map.removeFarFrom(Eigen::Vector3d::Zero(), 10.0);
  EXPECT_EQ(map.numVoxels(), 1u);
  EXPECT_EQ(map.numPoints(), 5u);
  MapNeighbor nb;
  EXPECT_FALSE(map.nearest({50.5f, 0.5f, 0.5f}, 1.0f, &nb));
  // A freed block is reused.
  map.addPoints({Eigen::Vector3f(-30.5f, 0.5f, 0.5f)});
  EXPECT_EQ(map.numVoxels(), 2u);
  EXPECT_TRUE(map.nearest({-30.4f, 0.5f, 0.5f}, 1.0f, &nb));
}

TEST(VoxelHashMap, FitsPlanesToPlanarVoxelsOnly) {
  VoxelHashMap map(1.0, 20, 0.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::vector<Eigen::Vector3f> pts;
  const Eigen::Vector3f n = Eigen::Vector3f(0.1f, -0.2f, 1.0f).normalized();
  for (int i = 0; i < 200; ++i) {
    // A tilted plane through (10.5, 0.5, 0.5) inside voxel (10, 0, 0), and a blob in voxel (0, 0,
    // 0).
    Eigen::Vector3f p(10.1f + 0.8f * u(rng), 0.1f + 0.8f * u(rng), 0.0f);
    p.z() = 0.5f - (n.x() * (p.x() - 10.5f) + n.y() * (p.y() - 0.5f)) / n.z() + noise(rng);
    pts.push_back(p);
    pts.emplace_back(u(rng), u(rng), u(rng));
  }
  map.addPoints(pts);
  MapNeighbor nb;
  ASSERT_TRUE(map.nearest({10.5f, 0.5f, 0.5f}, 0.5f, &nb));
  EXPECT_EQ(nb.plane->shape, VoxelShape::kPlanar);
  EXPECT_GT(std::abs(nb.plane->normal.dot(n)), 0.999f);
  EXPECT_LT(std::abs(n.dot(nb.plane->centroid - Eigen::Vector3f(10.5f, 0.5f, 0.5f))), 0.01f);
  ASSERT_TRUE(map.nearest({0.5f, 0.5f, 0.5f}, 0.5f, &nb));
  EXPECT_EQ(nb.plane->shape, VoxelShape::kScattered);
}

TEST(VoxelHashMap, MinimumSpacingRejectsNearDuplicates) {
  VoxelHashMap map(1.0, 20, 0.2);
  map.addPoints({{0.1f, 0.1f, 0.1f}, {0.15f, 0.1f, 0.1f}, {0.5f, 0.1f, 0.1f}});
  EXPECT_EQ(map.numPoints(), 2u);
}

TEST(VoxelDownsampler, KeepsFirstPointOfEveryOccupiedVoxel) {
  const auto pts = randomPoints(5000, 5.0f, 3);
  VoxelDownsampler ds;
  const auto kept = ds.downsample(pts, 0.5);
  std::unordered_map<std::uint64_t, Eigen::Vector3f> first;
  for (const auto& p : pts) {
    const auto key =
        packVoxelKey(voxelCoord(p.x(), 2.0f), voxelCoord(p.y(), 2.0f), voxelCoord(p.z(), 2.0f));
    first.emplace(key, p);
  }
  ASSERT_EQ(kept.size(), first.size());
  for (const auto& p : kept) {
    const auto key =
        packVoxelKey(voxelCoord(p.x(), 2.0f), voxelCoord(p.y(), 2.0f), voxelCoord(p.z(), 2.0f));
    EXPECT_TRUE(first.at(key).isApprox(p));
  }
}

TEST(StaticMap, OnePointPerVoxelAcrossCalls) {
  StaticMap map(1.0);
  map.add({{0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}});
  map.add({{0.3f, 0.3f, 0.3f}, {1.3f, 0.3f, 0.3f}, {NAN, 0.f, 0.f}});
  ASSERT_EQ(map.points().size(), 2u);
  EXPECT_TRUE(map.points()[0].isApprox(Eigen::Vector3f(0.1f, 0.1f, 0.1f)));
}

}  // namespace
}  // namespace slammot
