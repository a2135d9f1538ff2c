// LidarScanner::castColumn: one column's rays through Embree, shaded, noised and kept or dropped.

#include <algorithm>
#include <cmath>

#include "lidar_cast.hpp"
#include "ray_noise.hpp"
#include "sim/lidar/lidar_scanner.hpp"

namespace slammot::sim {
namespace {

/// Diffuse reflectivity per surface kind (dimensionless, [0, 1]).
float reflectivity(std::int32_t code) {
  switch (code) {
    case kHitGround: return 0.25f;
    case kHitBuilding: return 0.45f;
    case kHitObstacle: return 0.5f;
    default: return 0.6f;  // vehicle paint, glass averaged
  }
}

/// The rays of one packet: beams r0 .. r0 + kPacket - 1 of a column fired from `o` along R_c d.
/// The elevation tables are padded to whole packets (lanes past the last ring are invalid).
void fillPacket(RayHitPacket& rh, int* valid, int r0, int R, const Eigen::Matrix3f& R_c,
                const Eigen::Vector3f& o, float cos_az, float sin_az, const float* cos_el,
                const float* sin_el, const ScanConstants& k, float time) {
  for (int i = 0; i < kPacket; ++i) {
    const int r = r0 + i;
    valid[i] = r < R ? -1 : 0;
    const Eigen::Vector3f d =
        R_c * Eigen::Vector3f(cos_el[r] * cos_az, cos_el[r] * sin_az, sin_el[r]);
    rh.ray.org_x[i] = o.x();
    rh.ray.org_y[i] = o.y();
    rh.ray.org_z[i] = o.z();
    rh.ray.dir_x[i] = d.x();
    rh.ray.dir_y[i] = d.y();
    rh.ray.dir_z[i] = d.z();
    rh.ray.tnear[i] = k.tnear;
    rh.ray.tfar[i] = k.tfar;
    rh.ray.time[i] = time;
    rh.ray.mask[i] = ~0u;
    rh.ray.id[i] = static_cast<unsigned>(r);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
}

/// Intensity of a return: reflectivity, incidence and atmospheric attenuation.
float returnIntensity(const RayHitPacket& rh, int i, std::int32_t code, int obj,
                      const ScanConstants& k, float range) {
  Eigen::Vector3f n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
  if (obj >= 0) {  // instance normals come in box space: world = R S^-1 n (M^-T n)
    const ObjectNormalFrame& f = k.frames[static_cast<std::size_t>(obj)];
    const Eigen::Vector3f ns(n.x() / f.length_m, n.y() / f.width_m, n.z() / f.height_m);
    n = Eigen::Vector3f(f.cos_yaw * ns.x() - f.sin_yaw * ns.y(),
                        f.sin_yaw * ns.x() + f.cos_yaw * ns.y(), ns.z());
  }
  const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
  const float n_norm = n.norm();
  const float cos_inc = n_norm > 0.0f ? std::abs(n.dot(d)) / n_norm : 1.0f;
  return std::clamp(reflectivity(code) * cos_inc * std::exp(-k.attenuation_per_m * range), 0.0f,
                    1.0f);
}

}  // namespace

void LidarScanner::castColumn(const ScanConstants& k, int c, ReturnSink& sink,
                              ScanResult& out) const {
  const Scene::Impl& m = *k.scene;
  const int R = config_.rings(), N = config_.azimuth_steps;
  const auto cs = static_cast<std::size_t>(c);
  const double s = static_cast<double>(c) / N;
  const Eigen::Isometry3d T_c = interpolatePose(k.T_world_sensor_start, k.T_world_sensor_end, s);
  out.T_world_sensor_column[cs] = T_c;
  // Returns go to the sweep-start frame (motion compensated) or to the column's own frame.
  const Eigen::Isometry3d T_out_world =
      config_.motion_compensated ? k.T_start_world : T_c.inverse();
  const Eigen::Matrix3f R_c = T_c.linear().cast<float>();
  const Eigen::Vector3f o = T_c.translation().cast<float>();
  const auto time = static_cast<float>(columnTime_s(c));
  nearObjects(k.spheres, o, R_c * Eigen::Vector3f(cos_az_[cs], sin_az_[cs], 0.0f),
              R_c * Eigen::Vector3f(-sin_az_[cs], cos_az_[cs], 0.0f), k.tfar, sink.near);
  alignas(64) RayHitPacket rh;
  alignas(64) int valid[kPacket];
  alignas(64) int object_lanes[kPacket];
  for (int r0 = 0; r0 < R; r0 += kPacket) {
    fillPacket(rh, valid, r0, R, R_c, o, cos_az_[cs], sin_az_[cs], cos_el_.data(), sin_el_.data(),
               k, static_cast<float>(s));
    m.intersectStatic8(valid, rh);
    if (!sink.near.empty() && objectLanes(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z, rh.ray.tfar,
                                          valid, sink.near, object_lanes))
      m.intersectObjects8(object_lanes, rh);
    for (int i = 0; i < kPacket && r0 + i < R; ++i) {
      const std::size_t ray = cs * static_cast<std::size_t>(R) + static_cast<std::size_t>(r0 + i);
      const std::int32_t code = m.hitCode(rh.hit.instID[0][i], rh.hit.geomID[i]);
      out.ray_hit[ray] = code;
      if (code == kHitNothing) {
        out.ray_range_m[ray] = k.tfar;
        continue;
      }
      const float range = rh.ray.tfar[i];
      out.ray_range_m[ray] = range;
      const float intensity =
          returnIntensity(rh, i, code, m.objectIndex(rh.hit.instID[0][i]), k, range);
      const double noisy = range + config_.range_noise_sigma_m * gaussianFromKey(k.noise_key, ray);
      double p_drop = config_.dropout_probability;
      if (intensity < config_.weak_intensity_limit)
        p_drop +=
            config_.weak_dropout_probability * (1.0 - intensity / config_.weak_intensity_limit);
      if (noisy < config_.min_range_m || uniformFromKey(k.drop_key, ray) < p_drop) continue;
      const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
      const Eigen::Vector3d p_world = T_c.translation() + noisy * d.cast<double>();
      sink.xyz_m[sink.n] = (T_out_world * p_world).cast<float>();
      sink.intensity[sink.n] = intensity;
      sink.time_offset_s[sink.n] = time;
      sink.ring[sink.n] = static_cast<std::uint16_t>(r0 + i);
      sink.hit_id[sink.n] = code;
      ++sink.n;
    }
  }
}

}  // namespace slammot::sim
