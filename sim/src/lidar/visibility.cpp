#include "sim/lidar/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "scene_impl.hpp"
#include "slammot/core/angles.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {
namespace {

using Affine = Eigen::Matrix<double, 3, 4>;

Affine toAffine(const InstanceTransform& t) {
  Affine a;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 3; ++row) a(row, col) = t[static_cast<std::size_t>(3 * col + row)];
  return a;
}

/// Entry distance of a ray into the unit box, the ray given in box space (slab test; the ray
/// parameter is unchanged by the affine map), or +inf.
double rayUnitBox(const Eigen::Vector3d& ol, const Eigen::Vector3d& dl, double tnear, double tfar) {
  double t0 = tnear, t1 = tfar;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(dl[k]) < 1e-12) {
      if (std::abs(ol[k]) > 0.5) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (-0.5 - ol[k]) / dl[k], tb = (0.5 - ol[k]) / dl[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

double staticRange(const Scene::Impl& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                   float tnear, float tfar) {
  RTCRayHit rh{};
  rh.ray.org_x = float(o.x());
  rh.ray.org_y = float(o.y());
  rh.ray.org_z = float(o.z());
  rh.ray.dir_x = float(d.x());
  rh.ray.dir_y = float(d.y());
  rh.ray.dir_z = float(d.z());
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect1(m.static_scene, &ctx, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<double>::infinity()
                                                  : rh.ray.tfar;
}

}  // namespace

std::vector<ObjectVisibility> computeVisibility(const Scene& scene, const LidarScanner& scanner,
                                                const ScanResult& scan) {
  const auto& objects = scene.objects();
  const LidarConfig& cfg = scanner.config();
  const int R = cfg.rings(), N = cfg.azimuth_steps;
  const Scene::Impl& m = scene.impl();
  std::vector<ObjectVisibility> result(objects.size());
  constexpr double kDeg = 3.14159265358979323846 / 180.0;

  tbb::parallel_for(std::size_t{0}, objects.size(), [&](std::size_t i) {
    const SceneObject& obj = objects[i];
    const Affine M0 = toAffine(unitBoxTransform(obj.box_start_world));
    const Affine M1 = toAffine(unitBoxTransform(obj.box_end_world));
    // Bounding sphere of the box swept over the sweep.
    const Eigen::Vector3d centre = 0.5 * (M0.col(3) + M1.col(3));
    const double radius =
        0.5 * (M1.col(3) - M0.col(3)).norm() + 0.5 * obj.box_start_world.size_m().norm() + 0.05;
    ObjectVisibility& v = result[i];
    // Columns whose azimuth can see the sphere: between its azimuths at sweep start and end, plus
    // its angular half-width (all columns when the sensor is inside or the arc is wide).
    const auto& T_first = scan.T_world_sensor_column.front();
    const auto& T_last = scan.T_world_sensor_column.back();
    const Eigen::Vector3d v0 = T_first.linear().transpose() * (M0.col(3) - T_first.translation());
    const Eigen::Vector3d v1 = T_last.linear().transpose() * (M1.col(3) - T_last.translation());
    const double dxy = std::min(v0.head<2>().norm(), v1.head<2>().norm());
    int c_begin = 0, c_count = N;
    if (dxy - radius > cfg.max_range_m) return;
    if (dxy > 1.5 * radius) {
      const double az0 = std::atan2(v0.y(), v0.x());
      const double daz = angleDiff(std::atan2(v1.y(), v1.x()), az0);
      const double half = std::asin(radius / dxy) + 0.01;
      if (std::abs(daz) + 2.0 * half < 3.0) {
        const double az_hi = az0 + std::max(0.0, daz) + half;  // columns turn clockwise
        const double steps = N / (2.0 * 3.14159265358979323846);
        c_begin = static_cast<int>(std::floor((3.14159265358979323846 - az_hi) * steps));
        c_count = static_cast<int>(std::ceil((std::abs(daz) + 2.0 * half) * steps)) + 2;
      }
    }
    for (int cc = 0; cc < c_count; ++cc) {
      const int c = ((c_begin + cc) % N + N) % N;
      const Eigen::Isometry3d& T_c = scan.T_world_sensor_column[static_cast<std::size_t>(c)];
      const Eigen::Vector3d to = T_c.linear().transpose() * (centre - T_c.translation());
      const double d_xy = to.head<2>().norm(), dist = to.norm();
      if (dist - radius > cfg.max_range_m) continue;
      int ring_lo = 0, ring_hi = R - 1;
      if (dist > radius && d_xy > radius) {
        const double az_half = std::asin(radius / d_xy);
        if (std::abs(angleDiff(scanner.columnAzimuth_rad(c), std::atan2(to.y(), to.x()))) > az_half)
          continue;
        const double el = std::atan2(to.z(), d_xy), el_half = std::asin(radius / dist);
        // Rings are sorted by descending elevation.
        while (ring_lo < R && cfg.elevation_deg[ring_lo] * kDeg > el + el_half) ++ring_lo;
        while (ring_hi >= 0 && cfg.elevation_deg[ring_hi] * kDeg < el - el_half) --ring_hi;
      }
      const double s = static_cast<double>(c) / N;
      const Affine Ms = (1.0 - s) * M0 + s * M1;
      const Eigen::Matrix3d Ainv = Ms.leftCols<3>().inverse();
      const Eigen::Vector3d o = T_c.translation(), o_box = Ainv * (o - Ms.col(3));
      for (int r = ring_lo; r <= ring_hi; ++r) {
        const std::size_t k =
            static_cast<std::size_t>(c) * static_cast<std::size_t>(R) + static_cast<std::size_t>(r);
        const std::int32_t hit = scan.ray_hit[k];
        if (hit == obj.id) {
          ++v.rays_hit;
          ++v.rays_unoccluded;
          continue;
        }
        const Eigen::Vector3d d = T_c.linear() * scanner.direction(c, r);
        const double t_obj = rayUnitBox(o_box, Ainv * d, cfg.min_range_m, cfg.max_range_m);
        if (!std::isfinite(t_obj)) continue;
        double t_static = std::numeric_limits<double>::infinity();
        if (hit == kHitNothing) {
          t_static = std::numeric_limits<double>::infinity();
        } else if (hit < 0) {
          t_static = scan.ray_range_m[k];
        } else {
          t_static = staticRange(m, o, d, float(cfg.min_range_m), float(cfg.max_range_m));
        }
        if (t_obj < t_static) ++v.rays_unoccluded;
      }
    }
    v.visible_fraction =
        v.rays_unoccluded > 0 ? std::min(1.0, double(v.rays_hit) / v.rays_unoccluded) : 0.0;
  });
  return result;
}

}  // namespace slammot::sim
