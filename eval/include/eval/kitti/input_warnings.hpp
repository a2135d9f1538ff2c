#pragma once
// Non-fatal findings about input files (an empty ground-truth file, a tolerated seqmap mismatch).
// Readers report them here instead of printing, so the CLI decides where they go and tests can
// capture them.

#include <functional>
#include <string>

namespace slammot::eval {

using InputWarningSink = std::function<void(const std::string& message)>;

/// Reports `message` once per process (a file read once per method warns once). The default sink
/// prints "slammot: warning: <message>" to stderr.
void warnInput(const std::string& message);

/// Replaces the sink (tests); returns the previous one. An empty sink restores the default.
InputWarningSink setInputWarningSink(InputWarningSink sink);

}  // namespace slammot::eval
