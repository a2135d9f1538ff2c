#pragma once
// Writes a scored run into its folder: results.json and the CSV tables, each atomically.

#include <filesystem>
#include <string>
#include <vector>

#include "driver/run/method_evaluation.hpp"
#include "driver/run/results_json.hpp"
#include "driver/run/run_record.hpp"

namespace slammot::driver {

/// RunResults (the results.json content) of an evaluated run.
RunResults runResults(const RunRecord& run, const RunEvaluation& eval);

/// Writes results.json and every table of run_tables.hpp into `dir` (created when missing);
/// returns the file names written. Throws std::runtime_error naming the file on failure.
std::vector<std::string> writeRunOutputs(const std::filesystem::path& dir, const RunRecord& run,
                                         const RunEvaluation& eval);

}  // namespace slammot::driver
