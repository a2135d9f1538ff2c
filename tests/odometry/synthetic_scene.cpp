#include "synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slammot::test {
namespace {

Box3 makeBox(double x, double y, double z_bottom, double l, double w, double h, double yaw) {
  Box3 b;
  b.center_m = {x, y, z_bottom + 0.5 * h};
  b.length_m = l;
  b.width_m = w;
  b.height_m = h;
  b.yaw_rad = yaw;
  return b;
}

// Slab test in the box frame; returns the entry distance (or +inf).
double intersectBox(const Box3& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double c = std::cos(b.yaw_rad);
  const double s = std::sin(b.yaw_rad);
  const Eigen::Vector3d rel = o - b.center_m;
  const Eigen::Vector3d ol(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
  const Eigen::Vector3d dl(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  const Eigen::Vector3d half = 0.5 * b.size_m();
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dl[a]) < 1e-12) {
      if (std::abs(ol[a]) > half[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t1 = (-half[a] - ol[a]) / dl[a];
    double t2 = (half[a] - ol[a]) / dl[a];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
    if (t_near > t_far) return std::numeric_limits<double>::infinity();
  }
  return t_near > 0.0 ? t_near : std::numeric_limits<double>::infinity();
}

}  // namespace

SyntheticScene makeStreetScene(unsigned seed, double length_m) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SyntheticScene scene;
  for (int side = -1; side <= 1; side += 2) {
    double x = -60.0;
    while (x < length_m + 60.0) {
      const double l = 8.0 + 20.0 * u(rng);
      const double setback = 9.0 + 4.0 * u(rng);
      const double depth = 8.0 + 6.0 * u(rng);
      const double h = 6.0 + 14.0 * u(rng);
      scene.boxes_world.push_back(
          makeBox(x + 0.5 * l, side * (setback + 0.5 * depth), 0.0, l, depth, h, 0.0));
      x += l + 2.0 + 8.0 * u(rng);  // gap between buildings
    }
    for (double px = -50.0; px < length_m + 50.0; px += 12.0 + 6.0 * u(rng)) {
      scene.boxes_world.push_back(
          makeBox(px, side * (6.5 + 0.5 * u(rng)), 0.0, 0.3, 0.3, 5.0, 0.0));
    }
    for (double cx = -40.0; cx < length_m + 40.0; cx += 9.0 + 15.0 * u(rng)) {
      scene.boxes_world.push_back(
          makeBox(cx, side * 4.8, 0.0, 4.5, 1.8, 1.5, 0.05 * (u(rng) - 0.5)));
    }
  }
  for (double kx = -30.0; kx < length_m + 30.0; kx += 25.0 + 10.0 * u(rng)) {
    scene.boxes_world.push_back(makeBox(kx, u(rng) < 0.5 ? 7.8 : -7.8, 0.0, 1.2, 1.2, 1.0, u(rng)));
  }
  return scene;
}

double castRay(const SyntheticScene& scene, const std::vector<Box3>& extra_boxes_world,
               const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
               double max_range_m) {
  double best = std::numeric_limits<double>::infinity();
  if (direction.z() < -1e-9) best = -origin.z() / direction.z();
  for (const auto* boxes : {&scene.boxes_world, &extra_boxes_world}) {
    for (const Box3& b : *boxes) {
      // Cheap reject: the box's bounding circle must come within reach.
      const Eigen::Vector2d rel = (b.center_m - origin).head<2>();
      const double radius = 0.5 * std::hypot(b.length_m, b.width_m);
      if (rel.norm() - radius > std::min(best, max_range_m)) continue;
      const double dh = direction.head<2>().norm();
      if (dh > 1e-9) {
        const double along = rel.dot(direction.head<2>()) / dh;
        const double perp_sq = std::max(0.0, rel.squaredNorm() - along * along);
        if (perp_sq > radius * radius || along < -radius) continue;
      }
      best = std::min(best, intersectBox(b, origin, direction));
    }
  }
  return best <= max_range_m ? best : std::numeric_limits<double>::infinity();
}

PointCloud castSweep(const SyntheticScene& scene,
                     const std::function<Eigen::Isometry3d(double)>& T_world_sensor, double stamp_s,
                     const ScanPattern& pattern, std::mt19937& rng,
                     const std::vector<Box3>& extra_boxes_world) {
  std::normal_distribution<double> noise(0.0, pattern.range_noise_sigma_m);
  PointCloud cloud;
  cloud.reserve(static_cast<std::size_t>(pattern.rings * pattern.azimuth_steps));
  const double deg = M_PI / 180.0;
  for (int a = 0; a < pattern.azimuth_steps; ++a) {
    const double offset_s = pattern.sweep_period_s * a / pattern.azimuth_steps;
    const Eigen::Isometry3d T = T_world_sensor(stamp_s + offset_s);
    // Counter-clockwise from behind (-x), like a Velodyne seen from above.
    const double az = -M_PI + 2.0 * M_PI * a / pattern.azimuth_steps;
    for (int r = 0; r < pattern.rings; ++r) {
      const double el =
          (pattern.elevation_max_deg + (pattern.elevation_min_deg - pattern.elevation_max_deg) * r /
                                           std::max(1, pattern.rings - 1)) *
          deg;
      const Eigen::Vector3d dir_s(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                  std::sin(el));
      const double range = castRay(scene, extra_boxes_world, T.translation(), T.linear() * dir_s,
                                   pattern.max_range_m);
      if (!std::isfinite(range)) continue;
      cloud.xyz_m.push_back(((range + noise(rng)) * dir_s).cast<float>());
      cloud.time_offset_s.push_back(static_cast<float>(offset_s));
      cloud.ring.push_back(static_cast<std::uint16_t>(r));
      cloud.intensity.push_back(0.5f);
    }
  }
  return cloud;
}

}  // namespace slammot::test
