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

struct Scene::Impl {
  RTCDevice device = nullptr;
  RTCScene static_scene = nullptr;  ///< Ground, buildings, obstacles (built once).
  RTCScene unit_box = nullptr;      ///< Instanced by every object.
  RTCScene top = nullptr;           ///< Static instance + object instances.
  unsigned static_instance = RTC_INVALID_GEOMETRY_ID;
  std::vector<std::int32_t> static_geom_hit;  ///< static-scene geomID -> HitId code.
  std::vector<unsigned> pool;                 ///< Object instance geomIDs in `top`.
  std::vector<int> instance_object;           ///< top geomID -> index into objects(), -1 none.
  std::vector<std::int32_t> object_id;        ///< Per object index: GroundTruthObject id.
  std::vector<double> object_yaw_rad;         ///< Per object index, at sweep start (normals).

  /// HitId code (>= 0 object id) of an Embree hit, or kHitNothing. Inline: called per ray.
  std::int32_t hitCode(unsigned inst_id, unsigned geom_id) const {
    if (geom_id == RTC_INVALID_GEOMETRY_ID) return kHitNothing;
    if (inst_id == static_instance) return static_geom_hit[geom_id];  // static geomIDs all mapped
    const int index = objectIndex(inst_id);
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
