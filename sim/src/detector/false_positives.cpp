#include "false_positives.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include "sim/detector/detector_model.hpp"
#include "slammot/core/angles.hpp"

namespace slammot::sim::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Class sizes: the Frustum-PointNet KITTI class means (car 3.88 x 1.63 x 1.53, pedestrian
// 0.84 x 0.66 x 1.76, cyclist 1.76 x 0.60 x 1.73 m), with a spread about the width of KITTI's car
// size distribution (scaled for the small classes); clamped to plausible bodies.
Box3 plausibleSize(ObjectClass cls, std::mt19937_64& rng) {
  std::normal_distribution<double> n01;
  Box3 b;
  const double nl = n01(rng), nw = n01(rng), nh = n01(rng);
  if (cls == ObjectClass::kPedestrian) {
    b.length_m = std::clamp(0.84 + 0.12 * nl, 0.5, 1.2);
    b.width_m = std::clamp(0.66 + 0.08 * nw, 0.4, 0.9);
    b.height_m = std::clamp(1.76 + 0.1 * nh, 1.4, 2.0);
  } else if (cls == ObjectClass::kCyclist) {
    b.length_m = std::clamp(1.76 + 0.12 * nl, 1.4, 2.1);
    b.width_m = std::clamp(0.60 + 0.08 * nw, 0.4, 0.9);
    b.height_m = std::clamp(1.73 + 0.1 * nh, 1.4, 2.0);
  } else {
    b.length_m = std::clamp(3.88 + 0.35 * nl, 2.8, 5.5);
    b.width_m = std::clamp(1.63 + 0.12 * nw, 1.3, 2.1);
    b.height_m = std::clamp(1.53 + 0.12 * nh, 1.2, 2.0);
  }
  return b;
}

}  // namespace

const std::vector<double>& ClutterPicker::cumulative(double exponent) const {
  for (const auto& [k, sums] : cumulative_) {
    if (k == exponent) return sums;
  }
  std::vector<double> sums;
  sums.reserve(range2_.size());
  double sum = 0.0;
  for (double r2 : range2_) {
    sum += exponent == 2.0 ? r2 : std::pow(r2, 0.5 * exponent);
    sums.push_back(sum);
  }
  cumulative_.emplace_back(exponent, std::move(sums));
  return cumulative_.back().second;
}

std::size_t ClutterPicker::pick(double u, double exponent) const {
  const std::vector<double>& sums = cumulative(exponent);
  const auto it = std::upper_bound(sums.begin(), sums.end(), u * sums.back());
  const auto k = static_cast<std::size_t>(it - sums.begin());
  return candidates_[std::min(k, candidates_.size() - 1)];
}

double sweepRate(const DetectorProfile& p, double rate_in_fov) {
  return p.fp_rate_fov_deg >= 360.0 ? rate_in_fov : rate_in_fov * 360.0 / p.fp_rate_fov_deg;
}

double groundZ(const Frame& frame, const GroundTruthFrame& gt, double fallback_z_m) {
  if (gt.point_hit_id.size() != frame.points.size()) return fallback_z_m;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    if (gt.point_hit_id[i] != kHitGround) continue;
    const Eigen::Vector3f& p = frame.points.xyz_m[i];
    if (p.x() * p.x() + p.y() * p.y() > 900.0f) continue;
    sum += p.z();
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : fallback_z_m;
}

void placeBesideParked(const Box3& parked, double u_side, double u_gap, Box3& box) {
  const double side = u_side < 0.5 ? -1.0 : 1.0;
  const double offset = 0.5 * (parked.length_m + box.length_m) + 0.3 + 1.2 * u_gap;
  box.center_m = parked.center_m + side * offset * parked.heading();
  box.center_m.z() = parked.center_m.z() - 0.5 * parked.height_m + 0.5 * box.height_m;
  box.yaw_rad = parked.yaw_rad;
}

std::vector<Detection> drawFalsePositives(const DetectorConfig& config, const DetectorProfile& p,
                                          ObjectClass cls, const Frame& frame,
                                          const GroundTruthFrame& gt,
                                          const std::vector<Box3>& boxes_sensor,
                                          std::mt19937_64& rng) {
  std::vector<Detection> out;
  if (p.fp_rate_per_frame <= 0.0) return out;
  std::poisson_distribution<int> count_dist(sweepRate(p, p.fp_rate_per_frame));
  const int count = count_dist(rng);
  if (count == 0) return out;

  // Clutter candidates: building/obstacle returns and parked-vehicle returns in the FP range.
  std::unordered_map<int, std::size_t> parked_index;
  for (std::size_t k = 0; k < gt.objects.size(); ++k) {
    if (gt.objects[k].parked) parked_index[gt.objects[k].id] = k;
  }
  ClutterPicker picker;
  if (gt.point_hit_id.size() == frame.points.size()) {
    const double r_min2 = p.fp_min_range_m * p.fp_min_range_m;
    const double r_max2 = p.fp_max_range_m * p.fp_max_range_m;
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      const std::int32_t id = gt.point_hit_id[i];
      const bool wall = id == kHitBuilding || id == kHitObstacle;
      if (!wall && (id < 0 || parked_index.count(id) == 0)) continue;
      const Eigen::Vector3f& q = frame.points.xyz_m[i];
      const double r2 = static_cast<double>(q.x()) * q.x() + static_cast<double>(q.y()) * q.y();
      if (r2 >= r_min2 && r2 <= r_max2) picker.add(i, r2);
    }
  }
  const double ground_z = groundZ(frame, gt, config.ground_z_sensor_m);

  std::uniform_real_distribution<double> u01;
  std::exponential_distribution<double> excess(1.0 / std::max(p.fp_score_mean_excess, 1e-6));
  for (int k = 0; k < count; ++k) {
    Detection d;
    d.cls = cls;
    Box3 b = plausibleSize(cls, rng);
    const double u_place = u01(rng);
    const double u_pick = u01(rng);
    const double u_a = u01(rng);
    const double u_b = u01(rng);
    if (!picker.empty() && u_place < p.fp_on_clutter_fraction) {
      const std::size_t i = picker.pick(u_pick, p.fp_clutter_range_exponent);
      const Eigen::Vector3d q = frame.points.xyz_m[i].cast<double>();
      const std::int32_t id = gt.point_hit_id[i];
      if (id >= 0) {
        placeBesideParked(boxes_sensor[parked_index.at(id)], u_a, u_b, b);
      } else {
        // Straddling the wall: centre between the return and half a width toward the sensor.
        const Eigen::Vector2d dir = q.head<2>().normalized();
        b.center_m.head<2>() = q.head<2>() - dir * (0.5 * b.width_m * u_a);
        b.center_m.z() = ground_z + 0.5 * b.height_m;
        b.yaw_rad = wrapAngle(2.0 * kPi * u_b);
      }
    } else {
      const double r2_min = p.fp_min_range_m * p.fp_min_range_m;
      const double r2_max = p.fp_max_range_m * p.fp_max_range_m;
      const double r = std::sqrt(r2_min + (r2_max - r2_min) * u_a);
      const double az = 2.0 * kPi * u_b;
      b.center_m = Eigen::Vector3d(r * std::cos(az), r * std::sin(az), ground_z + 0.5 * b.height_m);
      b.yaw_rad = wrapAngle(2.0 * kPi * u_pick);
    }
    d.box_sensor = b;
    const double s = p.score_floor + excess(rng);
    if (!inScope(p, b.center_m)) continue;  // after every draw: the stream stays aligned
    d.raw_score = rawScoreFromLatent(p, s);
    d.confidence = replayConfidence(p, d.raw_score);
    out.push_back(d);
  }
  return out;
}

}  // namespace slammot::sim::detail
