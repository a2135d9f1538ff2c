#pragma once
// The side-by-side terminal table of every method (MOTA, HOTA, IDSW, ID recovery, ego ATE,
// per-stage ms/frame).

#include <string>
#include <vector>

#include "eval/run/method_scores.hpp"

namespace slammot::eval {

std::string formatResultsTable(const std::string& scenario, int frames,
                               const std::vector<MethodScores>& methods);

}  // namespace slammot::eval
