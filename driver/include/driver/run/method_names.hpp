#pragma once
// The methods of docs/method.md ("The methods compared") and the `--method` selection syntax.
// The names are the core's (toString(PipelineMethod)); the driver keeps no table of its own.

#include <string>
#include <vector>

#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot::driver {

/// conf, conf-pred, fg3dmot, ab3dmot, separate (table order).
const std::vector<PipelineMethod>& allMethods();
/// toString of allMethods(), in that order.
const std::vector<std::string>& allMethodNames();
bool isMethodName(const std::string& name);
/// toString of each.
std::vector<std::string> methodNames(const std::vector<PipelineMethod>& methods);
/// "all", one name, or a comma-separated list (duplicates dropped, order kept). Throws
/// std::invalid_argument naming the unknown entry and the valid names.
std::vector<PipelineMethod> parseMethodSelection(const std::string& text);

}  // namespace slammot::driver
