#pragma once
// The side-by-side terminal table of every method (MOTA, HOTA, IDSW, ID recovery, ego ATE,
// per-stage ms/frame).

#include <string>
#include <vector>

#include "driver/run/method_scores.hpp"

namespace slammot::driver {

std::string formatResultsTable(const std::string& scenario, int frames,
                               const std::vector<MethodScores>& methods);

}  // namespace slammot::driver
