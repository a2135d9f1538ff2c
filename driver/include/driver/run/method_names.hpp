#pragma once
// The method names of docs/method.md ("The methods compared") and the `--method` selection syntax.

#include <string>
#include <vector>

namespace slammot::driver {

/// conf, conf-pred, fg3dmot, ab3dmot, separate (table order).
const std::vector<std::string>& allMethodNames();
bool isMethodName(const std::string& name);
/// "all", one name, or a comma-separated list (duplicates dropped, order kept). Throws
/// std::invalid_argument naming the unknown entry and the valid names.
std::vector<std::string> parseMethodSelection(const std::string& text);

}  // namespace slammot::driver
