#pragma once
// What LidarScanner's block cast shares within one scan (private to sim/src/lidar).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "object_cull.hpp"
#include "scene_impl.hpp"

namespace slammot::sim {

/// Rays per Embree packet: 8, AVX2's native width. On AVX2 (no AVX-512) Embree serves
/// rtcIntersect16 through its stream filter, which repacks the rays into two packets of 8 with the
/// same kernels, so rtcIntersect8 gives the same hits (bit-identical scans) without the repacking.
constexpr int kPacket = 8;
using RayHitPacket = RTCRayHit8;

/// Diffuse reflectivity per surface kind (dimensionless, [0, 1]).
inline float reflectivity(std::int32_t code) {
  switch (code) {
    case kHitGround: return 0.25f;
    case kHitBuilding: return 0.45f;
    case kHitObstacle: return 0.5f;
    default: return 0.6f;  // vehicle paint, glass averaged
  }
}

/// What shading an object hit needs, per object, computed once per scan: the box's size (instance
/// normals come in unit-box space) and its heading.
struct ObjectNormalFrame {
  float length_m, width_m, height_m, cos_yaw, sin_yaw;
};

/// Per-scan constants, hoisted out of the per-ray loop.
struct ScanConstants {
  const Scene::Impl* scene = nullptr;
  std::vector<ObjectNormalFrame> frames;  ///< Per object index.
  std::vector<ObjectSphere> spheres;      ///< Per object index: where it is during the sweep.
  Eigen::Isometry3d T_world_sensor_start, T_world_sensor_end, T_start_world;
  std::uint64_t noise_key = 0, drop_key = 0;  ///< gaussianKey / uniformKey of the seed.
  float tnear = 0, tfar = 0, attenuation_per_m = 0;
  /// The LidarConfig fields of the noise and drop-out, for the AVX2 shading (shade_avx2.hpp).
  double min_range_m = 0, range_noise_sigma_m = 0, dropout_probability = 0;
  double weak_dropout_probability = 0, weak_intensity_limit = 0;
  bool motion_compensated = false;
  bool avx2 = false;  ///< Shade with shadePacketAvx2 (same bits) instead of shadeColumn.
};

/// Where one part of the sweep writes its kept returns, in ray order: raw arrays of at least the
/// part's ray count, so the per-ray loop neither grows vectors nor writes rays it drops.
struct ReturnSink {
  Eigen::Vector3f* xyz_m = nullptr;
  float* intensity = nullptr;
  float* time_offset_s = nullptr;
  std::uint16_t* ring = nullptr;
  std::int32_t* hit_id = nullptr;
  std::size_t n = 0;
};

/// Per lane (column) of a block: the frame its returns go to (rows of the 3x4 matrix) and its
/// ray origin, in double as shadeColumn computes them, and the column's first ray index.
struct ShadeLanes {
  alignas(32) double T_out[12][kPacket];
  alignas(32) double origin[3][kPacket];
  alignas(32) std::uint64_t ray0[kPacket];
};

/// A block's shaded rays in packet order (ring * kPacket + lane) until they are written out
/// column by column.
struct BlockShade {
  explicit BlockShade(std::size_t rays)
      : x(rays), y(rays), z(rays), intensity(rays), range(rays), code(rays), kept(rays) {}
  std::vector<float> x, y, z, intensity, range;  ///< Return (output frame), its ray's range.
  std::vector<std::int32_t> code;                ///< HitId code of the ray.
  std::vector<std::int32_t> kept;                ///< 1 where the ray gives a return.
};

/// What one part of the sweep reuses from block to block.
struct CastScratch {
  explicit CastScratch(int rings)
      : packets(new RayHitPacket[static_cast<std::size_t>(rings)]),
        shade(static_cast<std::size_t>(rings) * kPacket) {}
  /// The block's packets, one per ring; not zeroed (each is filled before its query).
  std::unique_ptr<RayHitPacket[]> packets;
  BlockShade shade;              ///< The block's shaded rays (AVX2 shading only).
  std::vector<NearObject> near;  ///< The objects the block's rays can reach.
};

}  // namespace slammot::sim
