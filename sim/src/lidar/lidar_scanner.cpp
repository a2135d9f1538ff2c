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

/// What shading an object hit needs, per object, computed once per scan: the box's size (instance
/// normals come in unit-box space) and its heading.
struct ObjectNormalFrame {
  float length_m, width_m, height_m, cos_yaw, sin_yaw;
};

namespace {

std::vector<ObjectNormalFrame> objectNormalFrames(const std::vector<SceneObject>& objects) {
  std::vector<ObjectNormalFrame> frames;
  frames.reserve(objects.size());
  for (const SceneObject& o : objects) {
    const Box3& b = o.box_start_world;
    frames.push_back({float(b.length_m), float(b.width_m), float(b.height_m),
                      std::cos(float(b.yaw_rad)), std::sin(float(b.yaw_rad))});
  }
  return frames;
}

/// The 16 rays of one packet: beams r0 .. r0 + 15 of a column fired from `o` along R_c d.
void fillPacket(RTCRayHit16& rh, int* valid, int r0, int R, const Eigen::Matrix3f& R_c,
                const Eigen::Vector3f& o, float cos_az, float sin_az, const float* cos_el,
                const float* sin_el, const LidarConfig& config, double s) {
  for (int i = 0; i < 16; ++i) {
    const int r = r0 + i;
    valid[i] = r < R ? -1 : 0;
    const auto rr = static_cast<std::size_t>(std::min(r, R - 1));
    const Eigen::Vector3f d =
        R_c * Eigen::Vector3f(cos_el[rr] * cos_az, cos_el[rr] * sin_az, sin_el[rr]);
    rh.ray.org_x[i] = o.x();
    rh.ray.org_y[i] = o.y();
    rh.ray.org_z[i] = o.z();
    rh.ray.dir_x[i] = d.x();
    rh.ray.dir_y[i] = d.y();
    rh.ray.dir_z[i] = d.z();
    rh.ray.tnear[i] = static_cast<float>(config.min_range_m);
    rh.ray.tfar[i] = static_cast<float>(config.max_range_m);
    rh.ray.time[i] = static_cast<float>(s);
    rh.ray.mask[i] = ~0u;
    rh.ray.id[i] = static_cast<unsigned>(r);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
}

/// Intensity of a return: reflectivity, incidence and atmospheric attenuation.
float returnIntensity(const RTCRayHit16& rh, int i, std::int32_t code, int obj,
                      const std::vector<ObjectNormalFrame>& frames, float range,
                      const LidarConfig& config) {
  Eigen::Vector3f n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
  if (obj >= 0) {  // instance normals come in box space: world = R S^-1 n (M^-T n)
    const ObjectNormalFrame& f = frames[static_cast<std::size_t>(obj)];
    const Eigen::Vector3f ns(n.x() / f.length_m, n.y() / f.width_m, n.z() / f.height_m);
    n = Eigen::Vector3f(f.cos_yaw * ns.x() - f.sin_yaw * ns.y(),
                        f.sin_yaw * ns.x() + f.cos_yaw * ns.y(), ns.z());
  }
  const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
  const float n_norm = n.norm();
  const float cos_inc = n_norm > 0.0f ? std::abs(n.dot(d)) / n_norm : 1.0f;
  return std::clamp(reflectivity(code) * cos_inc *
                        std::exp(-static_cast<float>(config.atmosphere_attenuation_per_m) * range),
                    0.0f, 1.0f);
}

}  // namespace

void LidarScanner::scan(const Scene& scene, const Eigen::Isometry3d& T_world_sensor_start,
                        const Eigen::Isometry3d& T_world_sensor_end, std::uint64_t seed,
                        ScanResult& out) const {
  const int R = config_.rings(), N = config_.azimuth_steps;
  const std::size_t n_rays = static_cast<std::size_t>(R) * static_cast<std::size_t>(N);
  out.ray_hit.assign(n_rays, kHitNothing);
  out.ray_range_m.assign(n_rays, static_cast<float>(config_.max_range_m));
  out.T_world_sensor_column.resize(static_cast<std::size_t>(N));
  out.ray_point.resize(n_rays);
  out.ray_intensity.resize(n_rays);
  out.ray_kept.assign(n_rays, 0);
  std::vector<int> kept_in_column(static_cast<std::size_t>(N), 0);
  const std::vector<ObjectNormalFrame> frames = objectNormalFrames(scene.objects());
  tbb::parallel_for(
      tbb::blocked_range<int>(0, N, 32),
      [&](const tbb::blocked_range<int>& cols) {
        for (int c = cols.begin(); c != cols.end(); ++c)
          kept_in_column[static_cast<std::size_t>(c)] =
              castColumn(scene, frames, c, T_world_sensor_start, T_world_sensor_end, seed, out);
      },
      tbb::static_partitioner());
  compactReturns(kept_in_column, out);
}

int LidarScanner::castColumn(const Scene& scene, const std::vector<ObjectNormalFrame>& frames,
                             int c, const Eigen::Isometry3d& T_world_sensor_start,
                             const Eigen::Isometry3d& T_world_sensor_end, std::uint64_t seed,
                             ScanResult& out) const {
  const Scene::Impl& m = scene.impl();
  const int R = config_.rings(), N = config_.azimuth_steps;
  const auto cs = static_cast<std::size_t>(c);
  const double s = static_cast<double>(c) / N;
  const Eigen::Isometry3d T_c = interpolatePose(T_world_sensor_start, T_world_sensor_end, s);
  out.T_world_sensor_column[cs] = T_c;
  // Returns go to the sweep-start frame (motion compensated) or to the column's own frame.
  const Eigen::Isometry3d T_out_world =
      config_.motion_compensated ? T_world_sensor_start.inverse() : T_c.inverse();
  const Eigen::Matrix3f R_c = T_c.linear().cast<float>();
  const Eigen::Vector3f o = T_c.translation().cast<float>();
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  RTCIntersectContext ctx;
  int kept = 0;
  for (int r0 = 0; r0 < R; r0 += 16) {
    fillPacket(rh, valid, r0, R, R_c, o, cos_az_[cs], sin_az_[cs], cos_el_.data(), sin_el_.data(),
               config_, s);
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
      const float intensity =
          returnIntensity(rh, i, code, m.objectIndex(rh.hit.instID[0][i]), frames, range, config_);
      const double noisy = range + config_.range_noise_sigma_m * hashGaussian(seed, k);
      double p_drop = config_.dropout_probability;
      if (intensity < config_.weak_intensity_limit)
        p_drop +=
            config_.weak_dropout_probability * (1.0 - intensity / config_.weak_intensity_limit);
      if (noisy < config_.min_range_m || hashUniform(seed, k, 3) < p_drop) continue;
      const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
      const Eigen::Vector3d p_world = T_c.translation() + noisy * d.cast<double>();
      out.ray_point[k] = (T_out_world * p_world).cast<float>();
      out.ray_intensity[k] = intensity;
      out.ray_kept[k] = 1;
      ++kept;
    }
  }
  return kept;
}

void LidarScanner::compactReturns(const std::vector<int>& kept_in_column, ScanResult& out) const {
  const int R = config_.rings(), N = config_.azimuth_steps;
  // Column c's returns start at first[c]: the cloud keeps ray order, filled column-parallel.
  std::vector<std::size_t> first(static_cast<std::size_t>(N) + 1, 0);
  for (std::size_t c = 0; c < kept_in_column.size(); ++c)
    first[c + 1] = first[c] + static_cast<std::size_t>(kept_in_column[c]);
  PointCloud& pc = out.points;
  const std::size_t n = first.back();
  pc.xyz_m.resize(n);
  pc.intensity.resize(n);
  pc.time_offset_s.resize(n);
  pc.ring.resize(n);
  out.hit_id.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, N, 64), [&](const tbb::blocked_range<int>& cols) {
    for (int c = cols.begin(); c != cols.end(); ++c) {
      std::size_t j = first[static_cast<std::size_t>(c)];
      const auto time = static_cast<float>(columnTime_s(c));
      for (int r = 0; r < R; ++r) {
        const std::size_t k =
            static_cast<std::size_t>(c) * static_cast<std::size_t>(R) + static_cast<std::size_t>(r);
        if (!out.ray_kept[k]) continue;
        pc.xyz_m[j] = out.ray_point[k];
        pc.intensity[j] = out.ray_intensity[k];
        pc.time_offset_s[j] = time;
        pc.ring[j] = static_cast<std::uint16_t>(r);
        out.hit_id[j] = out.ray_hit[k];
        ++j;
      }
    }
  });
}

}  // namespace slammot::sim
