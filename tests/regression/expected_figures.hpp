#pragma once
// A scenario's regression figures (the `expected:` block of its scenario.yaml):
//
//   expected:
//     frames: 150                 # the shortened run the figures apply to (first N frames)
//     conf: {mota_min: 0.8, hota_min: 0.6, idsw_max: 12, ate_rmse_max_m: 0.5}
//     ...                         # one entry per method of DESIGN 4.8, every bound optional
//
// and the check of a scored method against them. Parsed here, at the test's edge, from the raw
// text that sim::Scenario keeps (`expected_yaml`).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/run/method_scores.hpp"

namespace slammot::test {

/// Bounds on one method's figures; an absent bound is not checked.
struct MethodBounds {
  std::optional<double> mota_min;        ///< MOTA >= this.
  std::optional<double> hota_min;        ///< HOTA >= this.
  std::optional<int> idsw_max;           ///< ID switches <= this.
  std::optional<double> ate_rmse_max_m;  ///< Ego ATE RMSE (m, from the known start) <= this.
};

struct ExpectedFigures {
  int frames = 0;                                 ///< Length of the shortened run (> 0).
  std::map<std::string, MethodBounds> methods;    ///< Method name -> bounds.
};

/// Parses the block. Missing `frames`, an unknown key or method name, a non-numeric or
/// non-finite value, or an empty block -> std::invalid_argument naming `where` and the key.
ExpectedFigures parseExpectedFigures(const std::string& yaml_text, const std::string& where);

/// One message per bound that `scores` breaks, each naming scenario, method, metric, measured
/// value and bound ("roundabout / conf: MOTA 0.712 < mota_min 0.75"). A NaN figure breaks its
/// bound. Empty when every bound holds.
std::vector<std::string> checkFigures(const std::string& scenario, const eval::MethodScores& scores,
                                      const MethodBounds& bounds);

}  // namespace slammot::test
