#include "sim/lidar/lidar_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "lidar_cast.hpp"
#include "ray_noise.hpp"
#include "shade_avx2.hpp"

namespace slammot::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

template <class T>
void growTo(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

/// A sink over `pc` and `hit_id`, each array grown (never shrunk: the buffers live across scans,
/// and a caller may have emptied some) to `rays`.
ReturnSink sinkOver(PointCloud& pc, std::vector<std::int32_t>& hit_id, std::size_t rays) {
  growTo(pc.xyz_m, rays);
  growTo(pc.intensity, rays);
  growTo(pc.time_offset_s, rays);
  growTo(pc.ring, rays);
  growTo(hit_id, rays);
  return {pc.xyz_m.data(), pc.intensity.data(), pc.time_offset_s.data(),
          pc.ring.data(),  hit_id.data(),       0};
}

}  // namespace

void LidarScanner::scan(const Scene& scene, const Eigen::Isometry3d& T_world_sensor_start,
                        const Eigen::Isometry3d& T_world_sensor_end, std::uint64_t seed,
                        ScanResult& out) const {
  const int R = config_.rings(), N = config_.azimuth_steps;
  const std::size_t n_rays = static_cast<std::size_t>(R) * static_cast<std::size_t>(N);
  out.ray_hit.resize(n_rays);  // every entry is written by the cast
  out.ray_range_m.resize(n_rays);
  out.T_world_sensor_column.resize(static_cast<std::size_t>(N));
  ScanConstants k;
  k.scene = &scene.impl();
  k.frames = objectNormalFrames(scene.objects());
  k.spheres = sweptSpheres(scene.objects());
  k.T_world_sensor_start = T_world_sensor_start;
  k.T_world_sensor_end = T_world_sensor_end;
  k.T_start_world = T_world_sensor_start.inverse();
  k.noise_key = gaussianKey(seed);
  k.drop_key = uniformKey(seed, 3);
  k.tnear = static_cast<float>(config_.min_range_m);
  k.tfar = static_cast<float>(config_.max_range_m);
  k.attenuation_per_m = static_cast<float>(config_.atmosphere_attenuation_per_m);
  k.min_range_m = config_.min_range_m;
  k.range_noise_sigma_m = config_.range_noise_sigma_m;
  k.dropout_probability = config_.dropout_probability;
  k.weak_dropout_probability = config_.weak_dropout_probability;
  k.weak_intensity_limit = config_.weak_intensity_limit;
  k.motion_compensated = config_.motion_compensated;
  k.avx2 = avx2Shading();
  // Blocks of kPacket columns (one packet per ring), in parts of kPartBlocks blocks that TBB hands
  // to whichever thread is free (the sweep's cost is uneven: halves measured 7.4 and 4.4 ms). Part
  // 0 writes straight into the output, the others into their own buffers, appended in column order
  // afterwards (the cloud keeps ray order).
  constexpr int kPartBlocks = 8;
  const int blocks = (N + kPacket - 1) / kPacket;
  const int parts = (blocks + kPartBlocks - 1) / kPartBlocks;
  out.part_points.resize(static_cast<std::size_t>(parts));
  out.part_hit_id.resize(static_cast<std::size_t>(parts));
  std::vector<std::size_t> kept(static_cast<std::size_t>(parts), 0);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, parts, 1),
      [&](const tbb::blocked_range<int>& range) {
        CastScratch scratch(R);
        for (int p = range.begin(); p < range.end(); ++p) {
          const int c0 = p * kPartBlocks * kPacket, c1 = std::min(N, c0 + kPartBlocks * kPacket);
          const auto pp = static_cast<std::size_t>(p);
          ReturnSink sink = sinkOver(
              p == 0 ? out.points : out.part_points[pp], p == 0 ? out.hit_id : out.part_hit_id[pp],
              static_cast<std::size_t>(c1 - c0) * static_cast<std::size_t>(R));
          for (int c = c0; c < c1; c += kPacket) castBlock(k, c, sink, scratch, out);
          kept[pp] = sink.n;
        }
      },
      tbb::simple_partitioner());
  joinParts(kept, out);
}

void LidarScanner::joinParts(const std::vector<std::size_t>& kept, ScanResult& out) const {
  std::vector<std::size_t> first(kept.size() + 1, 0);
  for (std::size_t p = 0; p < kept.size(); ++p) first[p + 1] = first[p] + kept[p];
  PointCloud& pc = out.points;
  const std::size_t n = first.back();
  pc.xyz_m.resize(n);
  pc.intensity.resize(n);
  pc.time_offset_s.resize(n);
  pc.ring.resize(n);
  out.hit_id.resize(n);
  tbb::parallel_for(std::size_t{1}, kept.size(), [&](std::size_t p) {
    const PointCloud& src = out.part_points[p];
    const auto* hit = out.part_hit_id[p].data();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kept[p], 8192),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        const std::size_t a = r.begin(), b = r.end(), to = first[p] + a;
                        std::copy(src.xyz_m.begin() + a, src.xyz_m.begin() + b,
                                  pc.xyz_m.begin() + to);
                        std::copy(src.intensity.begin() + a, src.intensity.begin() + b,
                                  pc.intensity.begin() + to);
                        std::copy(src.time_offset_s.begin() + a, src.time_offset_s.begin() + b,
                                  pc.time_offset_s.begin() + to);
                        std::copy(src.ring.begin() + a, src.ring.begin() + b, pc.ring.begin() + to);
                        std::copy(hit + a, hit + b, out.hit_id.begin() + to);
                      });
  });
}

}  // namespace slammot::sim
