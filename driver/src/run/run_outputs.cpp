#include "driver/run/run_outputs.hpp"

#include "driver/run/run_tables.hpp"
#include "driver/run/trajectory_outputs.hpp"
#include "eval/run_paths.hpp"

namespace slammot::driver {

RunResults runResults(const RunRecord& run, const RunEvaluation& eval) {
  RunResults r;
  r.scenario = run.stream.scenario;
  r.seed = run.stream.seed;
  for (const auto& m : eval.methods) r.methods.push_back(m.scores);
  return r;
}

std::vector<std::string> writeRunOutputs(const std::filesystem::path& dir, const RunRecord& run,
                                         const RunEvaluation& eval) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  // Tables first, results.json last: a results.json present means the run's tables are complete.
  std::vector<std::pair<std::string, std::string>> files = runTrajectoryFiles(run);
  for (const auto& table : runTables(run, eval)) files.push_back(table);
  for (const auto& [name, text] : files) {
    eval::writeFileAtomic(dir / name, text);
    written.push_back(name);
  }
  eval::writeFileAtomic(dir / "results.json", toJson(runResults(run, eval)).dump(2) + "\n");
  written.push_back("results.json");
  return written;
}

}  // namespace slammot::driver
