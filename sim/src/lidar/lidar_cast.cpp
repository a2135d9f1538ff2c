// LidarScanner::castBlock: a block of columns' rays through Embree, then shaded, noised and kept
// or dropped column by column.

#include <algorithm>
#include <cmath>

#include "lidar_cast.hpp"
#include "ray_noise.hpp"
#include "shade_avx2.hpp"
#include "sim/lidar/lidar_scanner.hpp"

namespace slammot::sim {
namespace {

/// One column of a block: its pose at the firing time.
struct BlockColumn {
  Eigen::Isometry3d T_world_sensor;
};

/// The block's columns lane by lane (structure of arrays, so filling a packet vectorises): ray
/// origin, ray time, rotation (row-major) and azimuth; lanes past the last column repeat it.
struct BlockLanes {
  alignas(32) float o[3][kPacket];
  alignas(32) float time[kPacket];
  alignas(32) float R[9][kPacket];
  alignas(32) float cos_az[kPacket], sin_az[kPacket];
  alignas(32) int valid[kPacket];
};

/// A packet's lanes as one Eigen array (SIMD): the compiler did not vectorise the lane loop over
/// the packet's fields (it cannot rule out their aliasing the block's).
using Lanes = Eigen::Array<float, kPacket, 1>;
using LanesOut = Eigen::Map<Lanes, Eigen::Aligned32>;
using LanesIn = Eigen::Map<const Lanes, Eigen::Aligned32>;

/// The rays of ring r for the block's columns.
void fillRing(RayHitPacket& rh, int r, const BlockLanes& b, float cos_el, float sin_el,
              const ScanConstants& k) {
  // The sums in Eigen's order for Matrix3f * Vector3f, so the directions keep their bits.
  const Lanes x = cos_el * LanesIn(b.cos_az), y = cos_el * LanesIn(b.sin_az);
  LanesOut(rh.ray.dir_x) = LanesIn(b.R[0]) * x + LanesIn(b.R[1]) * y + LanesIn(b.R[2]) * sin_el;
  LanesOut(rh.ray.dir_y) = LanesIn(b.R[3]) * x + LanesIn(b.R[4]) * y + LanesIn(b.R[5]) * sin_el;
  LanesOut(rh.ray.dir_z) = LanesIn(b.R[6]) * x + LanesIn(b.R[7]) * y + LanesIn(b.R[8]) * sin_el;
  LanesOut(rh.ray.org_x) = LanesIn(b.o[0]);
  LanesOut(rh.ray.org_y) = LanesIn(b.o[1]);
  LanesOut(rh.ray.org_z) = LanesIn(b.o[2]);
  LanesOut(rh.ray.tnear) = Lanes::Constant(k.tnear);
  LanesOut(rh.ray.tfar) = Lanes::Constant(k.tfar);
  LanesOut(rh.ray.time) = LanesIn(b.time);
  std::fill_n(rh.ray.mask, kPacket, ~0u);
  std::fill_n(rh.ray.id, kPacket, static_cast<unsigned>(r));
  std::fill_n(rh.ray.flags, kPacket, 0u);
  std::fill_n(rh.hit.geomID, kPacket, RTC_INVALID_GEOMETRY_ID);
  std::fill_n(rh.hit.instID[0], kPacket, RTC_INVALID_GEOMETRY_ID);
}

/// Cosine of the incidence angle of a hit (1 for a degenerate normal); `frame` is the object's
/// for an object hit, else null.
float incidence(const RayHitPacket& rh, int i, const ObjectNormalFrame* frame,
                const Eigen::Vector3f& d) {
  Eigen::Vector3f n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
  if (frame) {  // instance normals come in box space: world = R S^-1 n (M^-T n)
    const ObjectNormalFrame& f = *frame;
    const Eigen::Vector3f ns(n.x() / f.length_m, n.y() / f.width_m, n.z() / f.height_m);
    n = Eigen::Vector3f(f.cos_yaw * ns.x() - f.sin_yaw * ns.y(),
                        f.sin_yaw * ns.x() + f.cos_yaw * ns.y(), ns.z());
  }
  const float n_norm = n.norm();
  return n_norm > 0.0f ? std::abs(n.dot(d)) / n_norm : 1.0f;
}

/// Lane i of the block's packets for the column at sweep fraction s, fired from pose T.
void setLane(int i, const Eigen::Isometry3d& T, double s, float cos_az, float sin_az,
             BlockLanes& lanes) {
  const Eigen::Matrix3f R_c = T.linear().cast<float>();
  const Eigen::Vector3f o = T.translation().cast<float>();
  for (int a = 0; a < 3; ++a) {
    lanes.o[a][i] = o[a];
    for (int b = 0; b < 3; ++b) lanes.R[3 * a + b][i] = R_c(a, b);
  }
  lanes.time[i] = static_cast<float>(s);
  lanes.cos_az[i] = cos_az;
  lanes.sin_az[i] = sin_az;
}

/// Lane i of the AVX2 shading's per-column constants (shadeColumn's T_out_world and origin).
void setShadeLane(const ScanConstants& k, int i, const Eigen::Isometry3d& T, std::size_t ray0,
                  ShadeLanes& shade) {
  const Eigen::Matrix4d T_out = (k.motion_compensated ? k.T_start_world : T.inverse()).matrix();
  for (int a = 0; a < 3; ++a) {
    shade.origin[a][i] = T.translation()[a];
    for (int b = 0; b < 4; ++b) shade.T_out[4 * a + b][i] = T_out(a, b);
  }
  shade.ray0[i] = ray0;
}

/// Records column c's rays (lane `lane` of the block) from the AVX2 shading into out.ray_* and
/// appends its kept returns to the sink, branch-free: every ray is written at the sink's end (the
/// sink holds at least the part's ray count), which only advances past kept ones.
void emitColumn(const BlockShade& s, int c, int lane, int R, float time, ReturnSink& sink,
                ScanResult& out) {
  const std::size_t ray0 = static_cast<std::size_t>(c) * static_cast<std::size_t>(R);
  std::int32_t* ray_hit = out.ray_hit.data() + ray0;
  float* ray_range = out.ray_range_m.data() + ray0;
  Eigen::Vector3f* xyz = sink.xyz_m;
  float *intensity = sink.intensity, *time_out = sink.time_offset_s;
  std::uint16_t* ring = sink.ring;
  std::int32_t* hit = sink.hit_id;
  std::size_t n = sink.n;
  for (int r = 0; r < R; ++r) {
    const std::size_t j = static_cast<std::size_t>(r) * kPacket + static_cast<std::size_t>(lane);
    ray_hit[r] = s.code[j];
    ray_range[r] = s.range[j];
    xyz[n] = Eigen::Vector3f(s.x[j], s.y[j], s.z[j]);
    intensity[n] = s.intensity[j];
    time_out[n] = time;
    ring[n] = static_cast<std::uint16_t>(r);
    hit[n] = s.code[j];
    n += static_cast<std::size_t>(s.kept[j]);
  }
  sink.n = n;
}

}  // namespace

void LidarScanner::castBlock(const ScanConstants& k, int c0, ReturnSink& sink, CastScratch& scratch,
                             ScanResult& out) const {
  const Scene::Impl& m = *k.scene;
  const int R = config_.rings(), N = config_.azimuth_steps, n = std::min(kPacket, N - c0);
  if (n <= 0) return;
  BlockColumn cols[kPacket];
  BlockLanes lanes;
  ShadeLanes shade;
  ColumnPlane planes[kPacket];
  for (int i = 0; i < kPacket; ++i) {
    const int c = c0 + std::min(i, n - 1);
    const auto cs = static_cast<std::size_t>(c);
    const double s = static_cast<double>(c) / N;
    const Eigen::Isometry3d T = interpolatePose(k.T_world_sensor_start, k.T_world_sensor_end, s);
    setLane(i, T, s, cos_az_[cs], sin_az_[cs], lanes);
    lanes.valid[i] = i < n ? -1 : 0;
    if (k.avx2) setShadeLane(k, i, T, cs * static_cast<std::size_t>(R), shade);
    if (i >= n) continue;
    cols[i].T_world_sensor = T;
    out.T_world_sensor_column[cs] = T;
    const Eigen::Matrix3f R_c = T.linear().cast<float>();
    planes[i] = {T.translation().cast<float>(),
                 R_c * Eigen::Vector3f(cos_az_[cs], sin_az_[cs], 0.0f),
                 R_c * Eigen::Vector3f(-sin_az_[cs], cos_az_[cs], 0.0f)};
  }
  nearObjects(k.spheres, planes, n, k.tfar, scratch.near);
  // Packets across the block's columns at one ring: neighbouring rays at one elevation are more
  // coherent than one column's beams (about 14 % less Embree time, same hits).
  alignas(64) int object_lanes[kPacket];
  for (int r = 0; r < R; ++r) {
    // The AVX2 path shades each packet at once, so one packet (in L1) serves every ring.
    RayHitPacket& rh = scratch.packets[k.avx2 ? 0 : static_cast<std::size_t>(r)];
    fillRing(rh, r, lanes, cos_el_[r], sin_el_[r], k);
    m.intersectStatic8(lanes.valid, rh);
    const bool objects =
        !scratch.near.empty() &&
        (k.avx2 ? objectLanesAvx2(rh, lanes.valid, scratch.near, object_lanes)
                : objectLanes(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z, rh.ray.tfar, lanes.valid,
                              scratch.near, object_lanes));
    if (objects) m.intersectObjects8(object_lanes, rh);
    if (k.avx2) shadePacketAvx2(k, rh, r, shade, scratch.shade);
  }
  for (int i = 0; i < n; ++i) {
    if (k.avx2)
      emitColumn(scratch.shade, c0 + i, i, R, static_cast<float>(columnTime_s(c0 + i)), sink, out);
    else
      shadeColumn(k, c0 + i, cols[i].T_world_sensor, scratch, i, sink, out);
  }
}

void LidarScanner::shadeColumn(const ScanConstants& k, int c, const Eigen::Isometry3d& T_c,
                               const CastScratch& scratch, int lane, ReturnSink& sink,
                               ScanResult& out) const {
  // Everything the loop reads is copied into locals first: the expf call may write errno, so the
  // compiler would otherwise reload members, pointers and poses from memory after every ray.
  const Scene::Impl& m = *k.scene;
  const int R = config_.rings(), i = lane;
  const std::size_t ray0 = static_cast<std::size_t>(c) * static_cast<std::size_t>(R);
  // Returns go to the sweep-start frame (motion compensated) or to the column's own frame.
  const Eigen::Isometry3d T_out_world =
      config_.motion_compensated ? k.T_start_world : T_c.inverse();
  const Eigen::Vector3d origin = T_c.translation();
  const auto time = static_cast<float>(columnTime_s(c));
  const float tfar = k.tfar, attenuation = k.attenuation_per_m;
  const double sigma = config_.range_noise_sigma_m, p_drop0 = config_.dropout_probability,
               weak_p = config_.weak_dropout_probability, weak = config_.weak_intensity_limit,
               min_range = config_.min_range_m;
  const std::uint64_t noise_key = k.noise_key, drop_key = k.drop_key;
  const ObjectNormalFrame* frames = k.frames.data();
  const RayHitPacket* packets = scratch.packets.get();
  std::int32_t* ray_hit = out.ray_hit.data() + ray0;
  float* ray_range = out.ray_range_m.data() + ray0;
  Eigen::Vector3f* xyz = sink.xyz_m;
  float *intensity_out = sink.intensity, *time_out = sink.time_offset_s;
  std::uint16_t* ring_out = sink.ring;
  std::int32_t* hit_out = sink.hit_id;
  std::size_t kept = sink.n;
  for (int r = 0; r < R; ++r) {
    const RayHitPacket& rh = packets[r];
    const int obj = m.objectIndex(rh.hit.instID[0][i]);
    const std::int32_t code = m.hitCode(rh.hit.instID[0][i], rh.hit.geomID[i], obj);
    ray_hit[r] = code;
    if (code == kHitNothing) {
      ray_range[r] = tfar;
      continue;
    }
    const float range = rh.ray.tfar[i];
    ray_range[r] = range;
    const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
    const float cos_inc = incidence(rh, i, obj >= 0 ? &frames[obj] : nullptr, d);
    const float intensity =
        std::clamp(reflectivity(code) * cos_inc * std::exp(-attenuation * range), 0.0f, 1.0f);
    const std::uint64_t ray = ray0 + static_cast<std::size_t>(r);
    const double noisy = range + sigma * gaussianFromKey(noise_key, ray);
    double p_drop = p_drop0;
    if (intensity < weak) p_drop += weak_p * (1.0 - intensity / weak);
    if (noisy < min_range || uniformFromKey(drop_key, ray) < p_drop) continue;
    const Eigen::Vector3d p_world = origin + noisy * d.cast<double>();
    xyz[kept] = (T_out_world * p_world).cast<float>();
    intensity_out[kept] = intensity;
    time_out[kept] = time;
    ring_out[kept] = static_cast<std::uint16_t>(r);
    hit_out[kept] = code;
    ++kept;
  }
  sink.n = kept;
}

}  // namespace slammot::sim
