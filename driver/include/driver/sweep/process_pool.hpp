#pragma once
// A local pool of child processes: at most `jobs` at once, each with stdout and stderr sent to
// its own log file, each in its own process group and ended with this process (SIGTERM, even
// when this one is SIGKILLed). Independent processes because libsumo allows one simulation per
// process. A stop signal (stop_signal.hpp) ends every running child's group and throws
// Interrupted.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace slammot::driver {

struct ProcessSpec {
  std::vector<std::string> argv;   ///< argv[0] is the executable's path.
  std::filesystem::path log_path;  ///< Created (with parents) before the start.
};

/// (finished, total, failed so far) after each process ends.
using PoolProgressFn = std::function<void(int, int, int)>;

/// Runs every spec; returns each one's exit status in order (128 + signal when killed, 127 when
/// it could not start).
std::vector<int> runProcessPool(const std::vector<ProcessSpec>& specs, int jobs,
                                const PoolProgressFn& progress = {});

}  // namespace slammot::driver
