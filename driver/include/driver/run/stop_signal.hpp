#pragma once
// SIGINT and SIGTERM stop a command cleanly: the handler only records the signal; the frame and
// job loops poll it (throwIfStopped) and unwind, so every folder is marked incomplete, child
// processes are ended and no .tmp file is left behind (README "Exit codes": 128 + signal).

#include <stdexcept>
#include <string>

namespace slammot::driver {

/// Thrown by throwIfStopped() once a stop signal arrived; commands map it to 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT/SIGTERM handlers (idempotent). The CLI's main() calls it first.
void installStopHandlers();

/// The stop signal received so far (SIGINT or SIGTERM), 0 when none.
int stopSignal();

/// Throws Interrupted when a stop signal arrived.
void throwIfStopped();

/// "SIGTERM", "SIGINT", or "signal N".
std::string signalName(int signal);

/// The exit status of a command stopped by `signal` (the shell's convention: 130, 143).
inline int interruptedExitCode(int signal) { return 128 + signal; }

/// The exit status of a command that failed with `otherwise`: 128 + signal once a stop signal
/// arrived (whatever the failure it caused), else `otherwise`.
inline int failureExitCode(int otherwise) {
  const int s = stopSignal();
  return s != 0 ? interruptedExitCode(s) : otherwise;
}

/// For tests: forget a recorded signal.
void clearStopSignalForTest();

}  // namespace slammot::driver
