#pragma once
// Binary input (a .net.xml.gz, an image, a PCD given as the scenario) is reported as such, with
// the first offending byte in hex, never echoed to the terminal by a parser's error message.

#include <filesystem>
#include <string>
#include <string_view>

namespace slammot::sim {

/// "" for text (UTF-8 without NUL or control bytes other than tab, CR, LF, form feed), else why
/// not, with the line and column of the first bad byte ("byte 0x89 at 1:1").
std::string whyNotText(std::string_view content);

/// Throws ScenarioError "<file>: not a text file (byte 0x89 at 1:1): <what> must be ..." when
/// `file` is binary. `what` names the role, e.g. "a scenario YAML file".
void requireTextFile(const std::filesystem::path& file, const std::string& what);

}  // namespace slammot::sim
