#pragma once
// False positives of the detector emulator (internal to sim/src/detector).

#include <random>
#include <utility>
#include <vector>

#include "sim/detector/detector_config.hpp"
#include "slammot/core/detection.hpp"
#include "slammot/core/frame.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim::detail {

/// A false-positive rate counted in the profile's `fp_rate_fov_deg` as a rate per 360-degree sweep.
double sweepRate(const DetectorProfile& p, double rate_in_fov);

/// Mean z of ground returns within 30 m (sensor frame), the height false positives stand on;
/// `fallback_z_m` when the frame has none.
double groundZ(const Frame& frame, const GroundTruthFrame& gt, double fallback_z_m);

/// Picks clutter returns with a weight r^k (r: the return's horizontal range, k: the profile's
/// `fp_clutter_range_exponent`). k = 2 makes every square metre of clutter seen as likely: LiDAR
/// returns crowd near the sensor (density ~ 1 / r^2), and picking them uniformly (k = 0) put the
/// emulated car false positives at a median 12-22 m where PointRCNN's lie at 45 m; its pedestrian
/// detector's lie nearer (eval/BENCHMARKS.md, "False positives where the detector puts them").
class ClutterPicker {
 public:
  ClutterPicker() = default;
  /// Point indices with their horizontal range squared, as the caller's range cut computed it.
  void add(std::size_t point_index, double range2) {
    candidates_.push_back(point_index);
    range2_.push_back(range2);
  }
  bool empty() const { return candidates_.empty(); }
  /// The candidate (a point index) for u in [0, 1) under the weight r^exponent.
  std::size_t pick(double u, double exponent) const;

 private:
  const std::vector<double>& cumulative(double exponent) const;

  std::vector<std::size_t> candidates_;
  std::vector<double> range2_;  ///< r^2 of each candidate
  /// Running sums of the weights, per exponent asked for (one or two per frame).
  mutable std::vector<std::pair<double, std::vector<double>>> cumulative_;
};

/// `box` moved to the next slot of the parked row of `parked`: one car length plus a gap of
/// 0.3 + 1.2 u_gap m ahead of it (u_side >= 0.5) or behind, on its ground, with its heading.
/// A box there matches no ground truth.
void placeBesideParked(const Box3& parked, double u_side, double u_gap, Box3& box);

/// Poisson(sweepRate(p, p.fp_rate_per_frame)) boxes of class `cls` and its size, with low scores, a
/// share `fp_on_clutter_fraction` of them on clutter: building/obstacle returns (straddling the
/// wall) or the next slot of a parked row; the rest anywhere in the fp range annulus.
/// `boxes_sensor` holds the sensor-frame box of each gt object (index-aligned with gt.objects);
/// `config` gives the fallback ground height.
std::vector<Detection> drawFalsePositives(const DetectorConfig& config, const DetectorProfile& p,
                                          ObjectClass cls, const Frame& frame,
                                          const GroundTruthFrame& gt,
                                          const std::vector<Box3>& boxes_sensor,
                                          std::mt19937_64& rng);

}  // namespace slammot::sim::detail
