// The core stays pure (docs/method.md, "Pipeline"): nothing under slammot/ may include SUMO,
// Embree, yaml, file or console streams, or anything from sim/ or eval/.

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

/// Returns the forbidden includes found in `text` (one C++ source file).
std::vector<std::string> forbiddenIncludes(const std::string& text) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  static const std::vector<std::regex> kForbidden = {
      std::regex(R"(^libsumo/)"), std::regex(R"(^utils/traci)"), std::regex(R"(^embree\d?/)"),
      std::regex(R"(^yaml-cpp/)"), std::regex(R"(^fstream$)"),   std::regex(R"(^iostream$)"),
      std::regex(R"(^sim/)"),      std::regex(R"(^eval/)"),      std::regex(R"(^CLI/)"),
      std::regex(R"(^nlohmann/)"), std::regex(R"(^cstdio$)"),    std::regex(R"(^stdio\.h$)")};
  std::vector<std::string> found;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, kInclude)) continue;
    const std::string header = m[1];
    for (const auto& re : kForbidden) {
      if (std::regex_search(header, re)) found.push_back(header);
    }
  }
  return found;
}

TEST(Purity, CheckerFlagsForbiddenIncludes) {
  EXPECT_EQ(forbiddenIncludes("#include <libsumo/libsumo.h>\n").size(), 1u);
  EXPECT_EQ(forbiddenIncludes("  #  include \"sim/scene.hpp\"\n").size(), 1u);
  EXPECT_EQ(forbiddenIncludes("#include <iostream>\n#include <fstream>\n").size(), 2u);
  EXPECT_EQ(forbiddenIncludes("#include <embree3/rtcore.h>\n").size(), 1u);
  EXPECT_TRUE(forbiddenIncludes("#include <Eigen/Core>\n#include <ceres/ceres.h>\n").empty());
  EXPECT_TRUE(forbiddenIncludes("#include \"slammot/core/box3.hpp\"\n").empty());
}

TEST(Purity, CoreIncludesNoIoNoSimulatorNoEval) {
  const auto root = slammot::test::sourceDir() / "slammot";
  ASSERT_TRUE(std::filesystem::exists(root)) << root;
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp" && ext != ".h" && ext != ".cc") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    const auto bad = forbiddenIncludes(ss.str());
    EXPECT_TRUE(bad.empty()) << entry.path() << " includes " << bad.front();
    ++files;
  }
  EXPECT_GT(files, 5);
}

}  // namespace
