#include "driver/run/stop_signal.hpp"

#include <csignal>

namespace slammot::driver {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

// Async-signal-safe: one store, nothing else (no allocation, no I/O, no locks).
extern "C" void onStopSignal(int signal) { g_stop_signal = signal; }

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error("stopped by " + signalName(signal)), signal_(signal) {}

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // blocking reads and writes resume; loops poll the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stopSignal() { return static_cast<int>(g_stop_signal); }

void throwIfStopped() {
  if (const int s = stopSignal()) throw Interrupted(s);
}

std::string signalName(int signal) {
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGINT) return "SIGINT";
  return "signal " + std::to_string(signal);
}

void clearStopSignalForTest() { g_stop_signal = 0; }

}  // namespace slammot::driver
