#pragma once
// Helpers of the KITTI I/O tests: temporary folders and expecting a named parse error.

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "eval/kitti/parse_error.hpp"

namespace slammot::test {

/// A fresh folder under the system temp dir, removed at destruction.
class TempDir {
 public:
  /// Unique per process and call: ctest may run test cases in parallel processes.
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("slammot_kitti_" + tag + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Runs `fn`, expects a KittiParseError at (line, column) whose message names `source` and
/// contains `fragment`.
inline void expectParseError(const std::function<void()>& fn, const std::string& source, int line,
                             int column, const std::string& fragment) {
  try {
    fn();
    ADD_FAILURE() << "no error; expected " << source << ":" << line << ":" << column << " "
                  << fragment;
  } catch (const slammot::eval::KittiParseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.source(), source) << what;
    EXPECT_EQ(e.line(), line) << what;
    if (column > 0) {
      EXPECT_EQ(e.column(), column) << what;
    }
    EXPECT_NE(what.find(source), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

}  // namespace slammot::test
