#pragma once
// A scenario's regression figures (the `expected:` block of its scenario.yaml):
//
//   expected:
//     frames: 150                 # the shortened run the figures apply to (first N frames)
//     conf: {mota_min: 0.8, hota_min: 0.6, idsw_max: 12, ate_rmse_max_m: 0.5}
//     ...                         # one entry per method of docs/method.md, every bound optional
//     classes:                    # optional: the same per KITTI evaluation class
//       pedestrian:               # car | pedestrian | cyclist (results.json methods[].classes)
//         conf: {mota_min: 0.5, hota_min: 0.4, idsw_max: 9}
//
// and the check of a scored method against them, parsed from the scenario file's node
// (sim/scenario/scenario_file.hpp). Shared by the regression test (tests/regression) and `slammot
// check`.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "driver/run/method_scores.hpp"

namespace YAML {
class Node;
}

namespace slammot::driver {

/// Bounds on one method's figures; an absent bound is not checked.
struct MethodBounds {
  std::optional<double> mota_min;        ///< MOTA >= this.
  std::optional<double> hota_min;        ///< HOTA >= this.
  std::optional<int> idsw_max;           ///< ID switches <= this.
  std::optional<double> ate_rmse_max_m;  ///< Ego ATE RMSE (m, from the known start) <= this.
};

struct ExpectedFigures {
  int frames = 0;                               ///< Length of the shortened run (> 0).
  std::map<std::string, MethodBounds> methods;  ///< Method name -> bounds.
  /// Class name -> method name -> bounds on that class's figures.
  std::map<std::string, std::map<std::string, MethodBounds>> classes;
};

/// Parses the block. Missing `frames`, an unknown key or method name, a non-numeric or
/// non-finite value, or an empty block -> std::invalid_argument naming `where` and the key.
ExpectedFigures parseExpectedFigures(const std::string& yaml_text, const std::string& where);
/// As above, on the block's node (sim::ScenarioFile::yaml["expected"]).
ExpectedFigures parseExpectedFigures(const YAML::Node& block, const std::string& where);

/// One bound checked against a measured figure.
struct BoundCheck {
  std::string bound;      ///< Key of the expected block: mota_min, hota_min, idsw_max, ...
                          ///< (classes.<class>.mota_min, ... for class bounds)
  double measured = 0.0;  ///< NaN when the run gave none (fails).
  double threshold = 0.0;
  bool passed = false;
  std::string message;  ///< "roundabout / conf: MOTA 0.7120 < mota_min 0.7500" (>= when passed)
};

/// Every bound `bounds` sets, in the order mota_min, hota_min, idsw_max, ate_rmse_max_m.
std::vector<BoundCheck> checkBounds(const std::string& scenario, const MethodScores& scores,
                                    const MethodBounds& bounds);

/// Every class bound `expected` sets for `scores.method`, class by class (messages name the class:
/// "school-crossing / conf / pedestrian: MOTA ..."). A class missing from scores.classes gives one
/// failed check per bound, with a NaN measurement.
std::vector<BoundCheck> checkClassBounds(const std::string& scenario, const MethodScores& scores,
                                         const ExpectedFigures& expected);

/// One message per bound that `scores` breaks, each naming scenario, method, metric, measured
/// value and bound ("roundabout / conf: MOTA 0.712 < mota_min 0.75"). A NaN figure breaks its
/// bound. Empty when every bound holds.
std::vector<std::string> checkFigures(const std::string& scenario, const MethodScores& scores,
                                      const MethodBounds& bounds);

}  // namespace slammot::driver
