#pragma once
// A progress bar on stderr: redrawn in place on a terminal (at most ~10 times a second), a line
// every 10% otherwise (logs, CI), silent when disabled.

#include <chrono>
#include <cstdio>
#include <string>

namespace slammot::driver {

class ProgressBar {
 public:
  /// `unit`: what is counted ("frames", "jobs").
  ProgressBar(std::string label, std::string unit, bool enabled, std::FILE* out = stderr);
  void update(int done, int total);
  /// Ends the bar's line (prints the final state once).
  void finish();

 private:
  std::string label_;
  std::string unit_;
  bool enabled_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int last_decile_ = -1;
  int done_ = 0;
  int total_ = 0;
  bool drawn_ = false;
  void draw();
};

}  // namespace slammot::driver
