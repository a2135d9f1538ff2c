#include "driver/run/flood_watch.hpp"

#include "eval/kitti/input_warnings.hpp"

namespace slammot::driver {

void FloodWatch::observe(int frame, std::size_t count) {
  if (warned_ || limit_ < 1 || count <= static_cast<std::size_t>(limit_)) return;
  warned_ = true;
  eval::warnInput(
      where_ + ": frame " + std::to_string(frame) + " brings " + std::to_string(count) +
      " detections, more than tracker.flood_warning_detections = " + std::to_string(limit_) +
      "; association and the solve slow down with the count (later frames not reported)");
}

}  // namespace slammot::driver
