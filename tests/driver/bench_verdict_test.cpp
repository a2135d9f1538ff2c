// `slammot bench` marks each target: met when the stage's mean per frame is within it, MISSED
// otherwise, and the summary line agrees with the rows.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>

namespace {

TEST(BenchVerdicts, EveryTargetIsMarkedAsItsMeanSays) {
  const std::string cmd = std::string(SLAMMOT_CLI_PATH) + " bench smoke --frames 5 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p)) output += buf.data();
  ASSERT_EQ(pclose(p), 0) << output;
  int targets = 0, missed = 0;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find("<= ");
    if (at == std::string::npos) continue;
    // "ray cast   mean p50 p95 max <= 5 met": the mean is the first number after the name.
    const auto first_digit = line.find_first_of("0123456789");
    const double mean = std::stod(line.substr(first_digit));
    const double target = std::stod(line.substr(at + 3));
    const bool marked_missed = line.find("MISSED") != std::string::npos;
    EXPECT_EQ(marked_missed, mean > target) << line;
    EXPECT_TRUE(marked_missed || line.find(" met") != std::string::npos) << line;
    ++targets;
    missed += marked_missed ? 1 : 0;
  }
  EXPECT_EQ(targets, 2) << "ray cast and whole frame have targets: " << output;
  if (missed > 0)
    EXPECT_NE(output.find(std::to_string(missed) + " target(s) MISSED"), std::string::npos)
        << output;
  else
    EXPECT_NE(output.find("every target met"), std::string::npos) << output;
}

}  // namespace
