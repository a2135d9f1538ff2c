#pragma once
// results.json (docs/results-json.md): {"scenario", "seed", "methods": [{"method", "mota", ...}]}.
// Key names are stable: tests, sweeps and users' scripts read them. NaN is written as null.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/run/method_scores.hpp"

namespace slammot::driver {

struct RunResults {
  std::string scenario;
  std::uint64_t seed = 0;
  std::vector<MethodScores> methods;
};

nlohmann::json toJson(const MethodScores& scores);
nlohmann::json toJson(const RunResults& results);
/// Inverse of toJson; throws std::runtime_error naming `where` and the missing/mistyped key.
RunResults runResultsFromJson(const nlohmann::json& j, const std::string& where);
/// Reads and parses a results.json file (errors name the file).
RunResults readRunResults(const std::string& path);

}  // namespace slammot::driver
