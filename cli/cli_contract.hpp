#pragma once
// The CLI contract shared by every subcommand (README "Exit codes"): one validator per kind of
// numeric option, so `kitti --iou 2` fails exactly like `eval --iou 2`, and the exit codes
// 0 done, 1 input or runtime error, 2 usage or configuration error; 128 + signal (130, 143) when
// stopped by SIGINT/SIGTERM (driver/run/stop_signal.hpp).

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace slammot::cli {

constexpr int kExitDone = 0;
constexpr int kExitInputError = 1;
constexpr int kExitUsageError = 2;

/// A non-negative integer written as digits only. CLI11 converts "-3" into an unsigned option
/// by wrapping it (18446744073709551613), so unsigned options check the text first.
inline CLI::Validator unsignedInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "'" + text + "' is not a non-negative integer";
        return {};
      },
      "UINT", "unsigned integer");
}

/// A finite number parsed from the whole text, or nothing.
inline bool parseNumber(const std::string& text, double& v) {
  errno = 0;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

/// A number accepted by `ok`; otherwise "'<text>' is not <what>".
template <typename Pred>
CLI::Validator numberCheck(Pred ok, const std::string& what, const std::string& name) {
  return CLI::Validator(
      [ok, what](std::string& text) -> std::string {
        double v = 0.0;
        if (!parseNumber(text, v) || !ok(v)) return "'" + text + "' is not " + what;
        return {};
      },
      name, what);
}

/// A match threshold on IoU: in (0, 1] (0 would match every pair, above 1 none).
inline CLI::Validator iouThreshold() {
  return numberCheck([](double v) { return v > 0.0 && v <= 1.0; }, "an IoU threshold in (0, 1]",
                     "(0,1]");
}
/// Counts (frames, gap lengths and starts): >= 0.
inline CLI::Validator nonNegative() {
  return numberCheck([](double v) { return v >= 0.0; }, "a number >= 0", ">=0");
}
/// Sizes, distances, process counts: > 0.
inline CLI::Validator positive() {
  return numberCheck([](double v) { return v > 0.0; }, "a number > 0", ">0");
}

}  // namespace slammot::cli
