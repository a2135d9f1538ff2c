#include <gtest/gtest.h>

#include <fstream>

#include "driver/sweep/process_pool.hpp"
#include "driver_test_stream.hpp"

namespace slammot::driver {
namespace {

TEST(ProcessPool, ExitStatusesInOrderAndLogsCaptured) {
  const auto dir = test::freshTempDir("pool");
  std::vector<ProcessSpec> specs;
  for (int i = 0; i < 5; ++i)
    specs.push_back({{"/bin/sh", "-c",
                      "echo job " + std::to_string(i) + "; exit " + std::to_string(i % 2 ? 3 : 0)},
                     dir / ("job" + std::to_string(i)) / "log.txt"});
  specs.push_back({{"/nonexistent/binary"}, dir / "bad.log"});
  int last_done = 0, last_failed = 0;
  const auto status = runProcessPool(specs, 2, [&](int done, int total, int failed) {
    EXPECT_EQ(total, 6);
    last_done = done;
    last_failed = failed;
  });
  EXPECT_EQ(status, (std::vector<int>{0, 3, 0, 3, 0, 127}));
  EXPECT_EQ(last_done, 6);
  EXPECT_EQ(last_failed, 3);
  std::ifstream log(dir / "job2" / "log.txt");
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "job 2");
}

TEST(ProcessPool, RejectsZeroJobs) { EXPECT_THROW(runProcessPool({}, 0), std::invalid_argument); }

}  // namespace
}  // namespace slammot::driver
