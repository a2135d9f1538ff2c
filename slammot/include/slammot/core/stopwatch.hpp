#pragma once
// Wall time of a stage, for the per-frame timings the core reports (no I/O).

#include <chrono>

namespace slammot {

/// Milliseconds from `t0` to now on the steady clock.
inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace slammot
