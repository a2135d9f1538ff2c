#pragma once
// Embree handles behind Scene (private to sim/src/lidar).

#include <array>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>

#include "sim/lidar/scene.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {

/// Column-major 3x4 (Embree RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR) mapping the unit box
/// [-0.5, 0.5]^3 onto a world box: scale (l, w, h), rotate by yaw, translate to the centre.
using InstanceTransform = std::array<float, 12>;
InstanceTransform unitBoxTransform(const Box3& box);

/// Two top-level scenes instead of one over both: rays query the static scene directly (no
/// instance level, a high-quality BVH built once), then the objects with tfar at the static hit.
/// One scene over both would either wrap the static scene in an instance (one more level for every
/// ray) or rebuild the static BVH each frame; the hits are the same either way.
struct Scene::Impl {
  RTCDevice device = nullptr;
  RTCScene static_scene = nullptr;  ///< Ground, buildings, obstacles (built once).
  RTCScene unit_box = nullptr;      ///< Instanced by every object.
  RTCScene objects = nullptr;       ///< Object instances (2 motion time steps), rebuilt per frame.
  bool has_objects = false;         ///< Any instance enabled: else the objects query is skipped.
  std::vector<std::int32_t> static_geom_hit;  ///< static-scene geomID -> HitId code.
  std::vector<unsigned> pool;                 ///< Object instance geomIDs in `objects`.
  std::vector<int> instance_object;           ///< objects geomID -> index into objects(), -1 none.
  std::vector<std::int32_t> object_id;        ///< Per object index: GroundTruthObject id.
  std::vector<double> object_yaw_rad;         ///< Per object index, at sweep start (normals).

  /// Static first hits of a packet (rays and hits initialised, instID[0] invalid).
  void intersectStatic8(const int* valid, RTCRayHit8& rh) const {
    intersect8(valid, static_scene, rh);
  }
  /// Object hits nearer than each valid lane's tfar (its static hit or max range).
  void intersectObjects8(const int* valid, RTCRayHit8& rh) const {
    if (has_objects) intersect8(valid, objects, rh);
  }
  static void intersect8(const int* valid, RTCScene scene, RTCRayHit8& rh) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect8(valid, scene, &ctx, &rh);
  }
  /// HitId code (>= 0 object id) of an Embree hit, or kHitNothing; `index` is
  /// objectIndex(inst_id). Inline: called per ray.
  std::int32_t hitCode(unsigned inst_id, unsigned geom_id, int index) const {
    if (geom_id == RTC_INVALID_GEOMETRY_ID) return kHitNothing;
    if (inst_id == RTC_INVALID_GEOMETRY_ID) return static_geom_hit[geom_id];  // all mapped
    return index >= 0 ? object_id[static_cast<std::size_t>(index)] : kHitNothing;
  }
  /// Object index of a hit (-1 for static geometry or nothing).
  int objectIndex(unsigned inst_id) const {
    if (inst_id == RTC_INVALID_GEOMETRY_ID || inst_id >= instance_object.size()) return -1;
    return instance_object[inst_id];
  }
};

/// Throws std::runtime_error with Embree's last error when one is pending.
void throwOnEmbreeError(RTCDevice device, const char* what);

}  // namespace slammot::sim
