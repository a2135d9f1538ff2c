#pragma once
// How the CLI reports a failed command line or command (README "Exit codes"): which exceptions
// are configuration errors, and the message for an unknown command.

#include <exception>
#include <string>
#include <vector>

namespace slammot::driver {

/// A bad scenario file (sim::ScenarioError) or option value (std::invalid_argument): exit 2,
/// usage or configuration error, rather than 1, input or runtime error.
bool isConfigurationError(const std::exception& e);

/// For `slammot evl`: CLI11 alone says "A subcommand is required"; this names the word, the
/// closest of `commands` and the list (two lines, to print as they are). Empty when argv[1] is
/// an option or one of `commands`.
std::string unknownCommandMessage(int argc, char** argv, const std::vector<std::string>& commands);

}  // namespace slammot::driver
