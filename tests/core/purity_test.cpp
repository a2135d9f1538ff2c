// The layers stay apart (docs/ARCHITECTURE.md): nothing under slammot/ may include SUMO, Embree,
// yaml, file or console streams, or anything from sim/, eval/ or driver/ (docs/method.md,
// "Pipeline"); eval/ includes no sim/, driver/ or yaml-cpp; cli/ includes only driver/, CLI11 and
// the standard library, and holds no for/while loops (the work is the driver's).

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

struct Include {
  std::string header;
  bool angled;  ///< <...> rather than "...".
};

std::vector<Include> includes(const std::string& text) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> found;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, kInclude)) found.push_back({m[2], m[1] == "<"});
  }
  return found;
}

/// The includes of `text` that match one of `forbidden`.
std::vector<std::string> forbiddenIncludes(const std::string& text,
                                           const std::vector<std::regex>& forbidden) {
  std::vector<std::string> found;
  for (const auto& inc : includes(text)) {
    for (const auto& re : forbidden) {
      if (std::regex_search(inc.header, re)) found.push_back(inc.header);
    }
  }
  return found;
}

const std::vector<std::regex>& coreForbidden() {
  static const std::vector<std::regex> kForbidden = {
      std::regex(R"(^libsumo/)"),  std::regex(R"(^utils/traci)"), std::regex(R"(^embree\d?/)"),
      std::regex(R"(^yaml-cpp/)"), std::regex(R"(^fstream$)"),    std::regex(R"(^iostream$)"),
      std::regex(R"(^sim/)"),      std::regex(R"(^eval/)"),       std::regex(R"(^driver/)"),
      std::regex(R"(^CLI/)"),      std::regex(R"(^nlohmann/)"),   std::regex(R"(^cstdio$)"),
      std::regex(R"(^stdio\.h$)")};
  return kForbidden;
}

const std::vector<std::regex>& evalForbidden() {
  static const std::vector<std::regex> kForbidden = {
      std::regex(R"(^sim/)"),     std::regex(R"(^driver/)"),    std::regex(R"(^yaml-cpp/)"),
      std::regex(R"(^libsumo/)"), std::regex(R"(^embree\d?/)"), std::regex(R"(^CLI/)")};
  return kForbidden;
}

/// The includes of a cli/ file that are not driver/, CLI11, a standard header or one of cli/'s
/// own headers (quoted, no folder).
std::vector<std::string> cliForeignIncludes(const std::string& text) {
  static const std::regex kAllowed(R"(^(driver|CLI)/)");
  static const std::regex kStandard(R"(^[a-z_]+$)");
  std::vector<std::string> found;
  for (const auto& inc : includes(text)) {
    const bool ok = std::regex_search(inc.header, kAllowed) ||
                    (inc.angled && std::regex_match(inc.header, kStandard)) ||
                    (!inc.angled && inc.header.find('/') == std::string::npos);
    if (!ok) found.push_back(inc.header);
  }
  return found;
}

/// `for (` and `while (` statements in `text` outside comments and string literals (a simple
/// scan: enough to keep loops out of the CLI).
int loopStatements(const std::string& text) {
  static const std::regex kComment(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  static const std::regex kString(R"("(\\.|[^"\\\n])*")");
  static const std::regex kLoop(R"(\b(for|while)\s*\()");
  const std::string code =
      std::regex_replace(std::regex_replace(text, kString, "\"\""), kComment, " ");
  return static_cast<int>(
      std::distance(std::sregex_iterator(code.begin(), code.end(), kLoop), std::sregex_iterator()));
}

/// Calls `check(path, text)` for every C++ source under sourceDir()/`folder`; returns the count.
int forEachSource(
    const std::string& folder,
    const std::function<void(const std::filesystem::path&, const std::string&)>& check) {
  const auto root = slammot::test::sourceDir() / folder;
  EXPECT_TRUE(std::filesystem::exists(root)) << root;
  if (!std::filesystem::exists(root)) return 0;
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp" && ext != ".h" && ext != ".cc") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    check(entry.path(), ss.str());
    ++files;
  }
  return files;
}

TEST(Purity, CheckerFlagsForbiddenIncludes) {
  const auto& core = coreForbidden();
  EXPECT_EQ(forbiddenIncludes("#include <libsumo/libsumo.h>\n", core).size(), 1u);
  EXPECT_EQ(forbiddenIncludes("  #  include \"sim/scene.hpp\"\n", core).size(), 1u);
  EXPECT_EQ(forbiddenIncludes("#include <iostream>\n#include <fstream>\n", core).size(), 2u);
  EXPECT_EQ(forbiddenIncludes("#include <embree3/rtcore.h>\n", core).size(), 1u);
  EXPECT_EQ(forbiddenIncludes("#include \"driver/run/run_command.hpp\"\n", core).size(), 1u);
  EXPECT_TRUE(forbiddenIncludes("#include <Eigen/Core>\n#include <ceres/ceres.h>\n", core).empty());
  EXPECT_TRUE(forbiddenIncludes("#include \"slammot/core/box3.hpp\"\n", core).empty());

  const auto& ev = evalForbidden();
  EXPECT_EQ(forbiddenIncludes("#include \"sim/scenario/scenario.hpp\"\n", ev).size(), 1u);
  EXPECT_EQ(forbiddenIncludes("#include \"driver/version.hpp\"\n", ev).size(), 1u);
  EXPECT_EQ(forbiddenIncludes("#include <yaml-cpp/yaml.h>\n", ev).size(), 1u);
  EXPECT_TRUE(forbiddenIncludes("#include <fstream>\n#include \"slammot/core/se3.hpp\"\n"
                                "#include <nlohmann/json.hpp>\n#include \"eval/run_paths.hpp\"\n",
                                ev)
                  .empty());
}

TEST(Purity, CheckerFlagsCliIncludesAndLoops) {
  EXPECT_TRUE(
      cliForeignIncludes("#include <iostream>\n#include <CLI/CLI.hpp>\n"
                         "#include \"cli_contract.hpp\"\n#include \"driver/run/run_command.hpp\"\n")
          .empty());
  EXPECT_EQ(cliForeignIncludes("#include \"sim/simulation.hpp\"\n").size(), 1u);
  EXPECT_EQ(cliForeignIncludes("#include \"eval/metrics/hota.hpp\"\n").size(), 1u);
  EXPECT_EQ(cliForeignIncludes("#include <yaml-cpp/yaml.h>\n#include <Eigen/Core>\n").size(), 2u);

  EXPECT_EQ(loopStatements("for (int i = 0; i < 5; ++i) x();\n"), 1);
  EXPECT_EQ(loopStatements("while(run.next(frame)) {}\ndo { x(); } while (y);\n"), 2);
  EXPECT_EQ(loopStatements("for (auto& e : registry) e.setup();\n"), 1);
  EXPECT_EQ(loopStatements("// for (a loop in a comment)\n/* while (here) */\n"
                           "cmd->add_option(\"--frames\", \"Stop for (N) frames\");\n"
                           "std::for_each(a, b, f); int format(); int awhile;\n"),
            0);
}

TEST(Purity, CoreIncludesNoIoNoSimulatorNoEval) {
  const int files = forEachSource("slammot", [](const auto& path, const std::string& text) {
    const auto bad = forbiddenIncludes(text, coreForbidden());
    EXPECT_TRUE(bad.empty()) << path << " includes " << bad.front();
  });
  EXPECT_GT(files, 5);
}

TEST(Purity, EvalIncludesNoSimNoDriverNoYaml) {
  const int files = forEachSource("eval", [](const auto& path, const std::string& text) {
    const auto bad = forbiddenIncludes(text, evalForbidden());
    EXPECT_TRUE(bad.empty()) << path << " includes " << bad.front();
  });
  EXPECT_GT(files, 5);
}

TEST(Purity, CliIncludesOnlyDriverAndHoldsNoLoops) {
  const int files = forEachSource("cli", [](const auto& path, const std::string& text) {
    const auto bad = cliForeignIncludes(text);
    EXPECT_TRUE(bad.empty()) << path << " includes " << bad.front()
                             << " (the CLI reaches eval/ and sim/ through driver/ only)";
    EXPECT_EQ(loopStatements(text), 0)
        << path << " holds a for/while loop: move it into a driver function";
  });
  EXPECT_GT(files, 3);
}

}  // namespace
