#pragma once
// Where tests find the repository and the shared KITTI data (overridable by environment).

#include <cstdlib>
#include <filesystem>
#include <string>

namespace slammot::test {

inline std::filesystem::path sourceDir() { return SLAMMOT_SOURCE_DIR; }

/// SLAMMOT_SHARED_DIR/kitti (the shared data folder beside the repository), or $SLAMMOT_KITTI_DIR.
inline std::filesystem::path kittiDir() {
  if (const char* env = std::getenv("SLAMMOT_KITTI_DIR")) return env;
  return std::filesystem::path(SLAMMOT_SHARED_DIR) / "kitti";
}

}  // namespace slammot::test

/// Skips the current test with a clear message when the shared KITTI folder is absent.
#define SLAMMOT_REQUIRE_KITTI()                                               \
  do {                                                                        \
    if (!std::filesystem::exists(slammot::test::kittiDir() / "label_02"))     \
      GTEST_SKIP() << "KITTI data not found at " << slammot::test::kittiDir() \
                   << " (set SLAMMOT_KITTI_DIR)";                             \
  } while (0)
