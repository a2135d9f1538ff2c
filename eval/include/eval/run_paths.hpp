#pragma once
// Where runs write their outputs (docs/cli.md: default runs/<scenario>-<time>/).

#include <ctime>
#include <filesystem>
#include <string>

namespace slammot::eval {

/// runs/<scenario>-<YYYYmmdd-HHMMSS> under `base` (UTC), for `slammot run` without --out.
std::filesystem::path defaultRunDir(const std::filesystem::path& base, const std::string& scenario,
                                    std::time_t now);

/// Writes `content` to `path` atomically: a temporary file beside it, then rename, so a crash
/// never leaves a half-written file and an existing one stays intact until the new one is whole.
/// Throws std::runtime_error naming the path on failure.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

}  // namespace slammot::eval
