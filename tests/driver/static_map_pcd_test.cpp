// The static map as PCD: round trip through PCL's reader, an empty map, and errors that name the
// file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "driver/map/static_map_pcd.hpp"

namespace slammot::driver {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "slammot_pcd_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(StaticMapPcd, RoundTripsThroughPcl) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 1000; ++i) points.emplace_back(0.5f * i, -0.25f * i, 1.0f + 0.001f * i);
  const fs::path file = scratch("map.pcd");
  writeStaticMapPcd(file, points);
  EXPECT_FALSE(fs::exists(fs::path(file.string() + ".tmp")));
  const auto back = readPcdPoints(file);
  ASSERT_EQ(back.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(back[i], points[i]) << i;
}

TEST(StaticMapPcd, EmptyMapIsRefusedAndWritesNothing) {
  const fs::path file = scratch("empty.pcd");
  fs::remove(file);
  EXPECT_THROW(writeStaticMapPcd(file, {}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file));
}

TEST(StaticMapPcd, ErrorsNameTheFile) {
  const fs::path missing_dir = scratch("no_such_dir") / "map.pcd";
  try {
    writeStaticMapPcd(missing_dir, {Eigen::Vector3f(1, 2, 3)});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir.string()), std::string::npos) << e.what();
  }
  const fs::path garbage = scratch("garbage.pcd");
  std::ofstream(garbage) << "not a point cloud\n";
  EXPECT_THROW(readPcdPoints(garbage), std::runtime_error);
  EXPECT_THROW(readPcdPoints(scratch("absent.pcd")), std::runtime_error);
}

}  // namespace
}  // namespace slammot::driver
