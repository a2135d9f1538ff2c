// Scenario regression: every committed scenario, shortened to its `expected.frames`, through the
// whole pipeline (SUMO -> LiDAR -> detector -> every method in lockstep -> evaluation), must meet
// the figures its scenario.yaml states. One test per scenario, so CTest runs each in its own
// process (libsumo allows one simulation per process) and `ctest -j` runs them in parallel.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../scenarios/scenario_list.hpp"
#include "driver/run/method_evaluation.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/resolved_run.hpp"
#include "driver/run/run_loop.hpp"
#include "driver/run/sim_frame_source.hpp"
#include "expected_figures.hpp"
#include "sim/scenario/scenario_file.hpp"

namespace slammot::test {
namespace {

class ScenarioRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioRegression, MeetsItsExpectedFigures) {
  const sim::ScenarioFile file = sim::loadScenarioFile(GetParam());
  const sim::Scenario& scenario = file.scenario;
  const std::string where = scenario.file.string();
  const ExpectedFigures expected = parseExpectedFigures(file.yaml["expected"], where);
  // The scenario's own detector/evaluation/tracker/odometry/joint blocks, as `slammot run`
  // resolves them.
  driver::RunOptions options;
  options.scenario = GetParam();
  options.frames = expected.frames;
  const driver::ResolvedRun run = driver::resolveRun(file, options);
  const driver::EvalSettings& settings = run.evaluation;

  // Every method must have figures: a method without them could regress unnoticed.
  for (const auto& m : driver::allMethodNames())
    ASSERT_TRUE(expected.methods.count(m)) << where << ": expected: no figures for method " << m;
  ASSERT_LE(expected.frames, driver::scenarioFrameCount(scenario))
      << where << ": expected.frames is longer than the scenario";

  std::vector<std::unique_ptr<driver::MethodRunner>> runners;
  for (const driver::MethodSetup& m : run.methods)
    runners.push_back(driver::makeMethodRunner(m, false));
  auto source = driver::makeSimFrameSource(run.scenario, run.detector);
  driver::RunRecord record = driver::runLockstep(*source, nullptr, runners, expected.frames);
  ASSERT_EQ(record.frameCount(), static_cast<std::size_t>(expected.frames))
      << scenario.name << ": the stream ended before expected.frames";
  record.stream.scenario = scenario.name;
  record.stream.seed = scenario.seed;

  const driver::RunEvaluation evaluation = driver::evaluateRun(record, settings);
  ASSERT_EQ(evaluation.methods.size(), runners.size());
  for (const auto& method : evaluation.methods) {
    const driver::MethodScores& s = method.scores;
    // The measured figures, so a log shows the margin left even when every bound holds.
    std::printf("%s / %s (%d frames): MOTA %.4f HOTA %.4f IDSW %d ATE RMSE %.3f m\n",
                scenario.name.c_str(), s.method.c_str(), expected.frames, s.mota, s.hota, s.idsw,
                s.ate_rmse);
    for (const auto& broken : checkFigures(scenario.name, s, expected.methods.at(s.method)))
      ADD_FAILURE() << broken << " (first " << expected.frames << " frames, " << where << ")";
    for (const auto& c : s.classes)
      if (expected.classes.count(c.name))
        std::printf("  %s: MOTA %.4f HOTA %.4f IDSW %d\n", c.name.c_str(), c.scores.mota,
                    c.scores.hota, c.scores.idsw);
    for (const auto& check : checkClassBounds(scenario.name, s, expected))
      if (!check.passed)
        ADD_FAILURE() << check.message << " (first " << expected.frames << " frames, " << where
                      << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioRegression, ::testing::ValuesIn(committedScenarios()),
                         scenarioParamName);

}  // namespace
}  // namespace slammot::test
