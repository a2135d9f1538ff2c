#pragma once
// One warning per stream when a frame brings more detections than the tracker is configured to
// expect (WindowConfig::flood_warning_detections): the run goes on, slower, and the user knows why.

#include <cstddef>
#include <string>

namespace slammot::driver {

class FloodWatch {
 public:
  /// `where` names the stream in the warning ("sequence 0003", "scenario smoke").
  FloodWatch(std::string where, int limit) : where_(std::move(where)), limit_(limit) {}

  /// Warns (through warnInput) the first time `count` exceeds the limit.
  void observe(int frame, std::size_t count);

 private:
  std::string where_;
  int limit_;
  bool warned_ = false;
};

}  // namespace slammot::driver
