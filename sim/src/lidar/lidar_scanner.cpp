#include "sim/lidar/lidar_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "ray_noise.hpp"
#include "scene_impl.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Diffuse reflectivity per surface kind (dimensionless, [0, 1]).
float reflectivity(std::int32_t code) {
  switch (code) {
    case kHitGround: return 0.25f;
    case kHitBuilding: return 0.45f;
    case kHitObstacle: return 0.5f;
    default: return 0.6f;  // vehicle paint, glass averaged
  }
}

}  // namespace

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& T0, const Eigen::Isometry3d& T1,
                                  double s) {
  const Eigen::Quaterniond q0(T0.linear()), q1(T1.linear());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q0.slerp(s, q1).toRotationMatrix();
  T.translation() = (1.0 - s) * T0.translation() + s * T1.translation();
  return T;
}

LidarScanner::LidarScanner(LidarConfig config) : config_(std::move(config)) {
  validateLidarConfig(config_, "LidarScanner: sensor");
  for (double e : config_.elevation_deg) {
    cos_el_.push_back(static_cast<float>(std::cos(e * kPi / 180.0)));
    sin_el_.push_back(static_cast<float>(std::sin(e * kPi / 180.0)));
  }
  for (int c = 0; c < config_.azimuth_steps; ++c) {
    cos_az_.push_back(static_cast<float>(std::cos(columnAzimuth_rad(c))));
    sin_az_.push_back(static_cast<float>(std::sin(columnAzimuth_rad(c))));
  }
}

double LidarScanner::columnTime_s(int column) const {
  return config_.sweepPeriod_s() * column / config_.azimuth_steps;
}

double LidarScanner::columnAzimuth_rad(int column) const {
  return kPi - 2.0 * kPi * column / config_.azimuth_steps;
}

Eigen::Vector3d LidarScanner::direction(int column, int ring) const {
  const auto c = static_cast<std::size_t>(column), r = static_cast<std::size_t>(ring);
  return Eigen::Vector3d(cos_el_[r] * cos_az_[c], cos_el_[r] * sin_az_[c], sin_el_[r]);
}

void LidarScanner::scan(const Scene& scene, const Eigen::Isometry3d& T_world_sensor_start,
                        const Eigen::Isometry3d& T_world_sensor_end, std::uint64_t seed,
                        ScanResult& out) const {
  const int R = config_.rings(), N = config_.azimuth_steps;
  const std::size_t n_rays = static_cast<std::size_t>(R) * static_cast<std::size_t>(N);
  const Scene::Impl& m = scene.impl();
  out.ray_hit.assign(n_rays, kHitNothing);
  out.ray_range_m.assign(n_rays, static_cast<float>(config_.max_range_m));
  out.T_world_sensor_column.resize(static_cast<std::size_t>(N));
  out.ray_point.resize(n_rays);
  out.ray_intensity.resize(n_rays);
  out.ray_kept.assign(n_rays, 0);
  const Eigen::Isometry3d T_start_world = T_world_sensor_start.inverse();
  const auto& objects = scene.objects();

  auto cast_columns = [&](const tbb::blocked_range<int>& cols) {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    RTCIntersectContext ctx;
    for (int c = cols.begin(); c != cols.end(); ++c) {
      const auto cs = static_cast<std::size_t>(c);
      const double s = static_cast<double>(c) / N;
      const Eigen::Isometry3d T_c = interpolatePose(T_world_sensor_start, T_world_sensor_end, s);
      out.T_world_sensor_column[cs] = T_c;
      const Eigen::Matrix3f R_c = T_c.linear().cast<float>();
      const Eigen::Vector3f o = T_c.translation().cast<float>();
      for (int r0 = 0; r0 < R; r0 += 16) {
        for (int i = 0; i < 16; ++i) {
          const int r = r0 + i;
          valid[i] = r < R ? -1 : 0;
          const int rr = std::min(r, R - 1);
          const Eigen::Vector3f d_s(cos_el_[static_cast<std::size_t>(rr)] * cos_az_[cs],
                                    cos_el_[static_cast<std::size_t>(rr)] * sin_az_[cs],
                                    sin_el_[static_cast<std::size_t>(rr)]);
          const Eigen::Vector3f d = R_c * d_s;
          rh.ray.org_x[i] = o.x();
          rh.ray.org_y[i] = o.y();
          rh.ray.org_z[i] = o.z();
          rh.ray.dir_x[i] = d.x();
          rh.ray.dir_y[i] = d.y();
          rh.ray.dir_z[i] = d.z();
          rh.ray.tnear[i] = static_cast<float>(config_.min_range_m);
          rh.ray.tfar[i] = static_cast<float>(config_.max_range_m);
          rh.ray.time[i] = static_cast<float>(s);
          rh.ray.mask[i] = ~0u;
          rh.ray.id[i] = static_cast<unsigned>(r);
          rh.ray.flags[i] = 0;
          rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect16(valid, m.top, &ctx, &rh);
        for (int i = 0; i < 16 && r0 + i < R; ++i) {
          const std::size_t k = cs * static_cast<std::size_t>(R) + static_cast<std::size_t>(r0 + i);
          const std::int32_t code = m.hitCode(rh.hit.instID[0][i], rh.hit.geomID[i]);
          if (code == kHitNothing) continue;
          const float range = rh.ray.tfar[i];
          out.ray_hit[k] = code;
          out.ray_range_m[k] = range;
          Eigen::Vector3f n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
          const int obj = m.objectIndex(rh.hit.instID[0][i]);
          if (obj >= 0) {  // instance normals come in box space: world = R S^-1 n (M^-T n)
            const Box3& b = objects[static_cast<std::size_t>(obj)].box_start_world;
            const Eigen::Vector3f ns(n.x() / float(b.length_m), n.y() / float(b.width_m),
                                     n.z() / float(b.height_m));
            const float cy = std::cos(float(b.yaw_rad)), sy = std::sin(float(b.yaw_rad));
            n = Eigen::Vector3f(cy * ns.x() - sy * ns.y(), sy * ns.x() + cy * ns.y(), ns.z());
          }
          const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
          const float n_norm = n.norm();
          const float cos_inc = n_norm > 0.0f ? std::abs(n.dot(d)) / n_norm : 1.0f;
          const float intensity = std::clamp(
              reflectivity(code) * cos_inc *
                  std::exp(-static_cast<float>(config_.atmosphere_attenuation_per_m) * range),
              0.0f, 1.0f);
          const double noisy = range + config_.range_noise_sigma_m * hashGaussian(seed, k);
          double p_drop = config_.dropout_probability;
          if (intensity < config_.weak_intensity_limit)
            p_drop += config_.weak_dropout_probability *
                      (1.0 - intensity / config_.weak_intensity_limit);
          if (noisy < config_.min_range_m || hashUniform(seed, k, 3) < p_drop) continue;
          const Eigen::Vector3d p_world = T_c.translation() + noisy * d.cast<double>();
          out.ray_point[k] = config_.motion_compensated
                                 ? (T_start_world * p_world).cast<float>()
                                 : (T_c.inverse() * p_world).cast<float>();
          out.ray_intensity[k] = intensity;
          out.ray_kept[k] = 1;
        }
      }
    }
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, N, 32), cast_columns, tbb::static_partitioner());

  PointCloud& pc = out.points;
  pc.clear();
  pc.reserve(n_rays);
  out.hit_id.clear();
  out.hit_id.reserve(n_rays);
  for (std::size_t k = 0; k < n_rays; ++k) {
    if (!out.ray_kept[k]) continue;
    const int c = static_cast<int>(k / static_cast<std::size_t>(R));
    pc.xyz_m.push_back(out.ray_point[k]);
    pc.intensity.push_back(out.ray_intensity[k]);
    pc.time_offset_s.push_back(static_cast<float>(columnTime_s(c)));
    pc.ring.push_back(static_cast<std::uint16_t>(k % static_cast<std::size_t>(R)));
    out.hit_id.push_back(out.ray_hit[k]);
  }
}

}  // namespace slammot::sim
