#pragma once
// The Embree 3 scene: static world built once, moving objects as box instances with two motion
// time steps (sweep start, sweep end) updated per frame; the ego is never in it.

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/lidar/static_world.hpp"
#include "slammot/core/box3.hpp"

namespace slammot::sim {

/// One object to place for a sweep. Embree interpolates its transform linearly between the two
/// boxes over ray time 0..1 (motion blur, Embree RTC_GEOMETRY_TYPE_INSTANCE with 2 time steps).
struct SceneObject {
  int id = -1;           ///< GroundTruthObject id (>= 0), returned per hit.
  Box3 box_start_world;  ///< At sweep start.
  Box3 box_end_world;    ///< At sweep end (equal to box_start_world for a static object).
};

class Scene {
 public:
  explicit Scene(const StaticWorld& world);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Replaces the objects of the scene and commits it.
  void setObjects(const std::vector<SceneObject>& objects);
  const std::vector<SceneObject>& objects() const { return objects_; }

  /// Opaque Embree handles, for the ray caster (lidar_scanner.cpp, visibility.cpp).
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  std::vector<SceneObject> objects_;
};

}  // namespace slammot::sim
