#pragma once
// Levenshtein distance, for the "did you mean" of unknown keys and commands.

#include <cstddef>
#include <string>

namespace slammot::driver {

std::size_t editDistance(const std::string& a, const std::string& b);

}  // namespace slammot::driver
