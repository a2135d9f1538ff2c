#include "sim/lidar/scene.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "scene_impl.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {
namespace {

using Tri = std::array<unsigned, 3>;

/// Adds one triangle mesh to `scene`, returns its geomID.
unsigned addMesh(RTCDevice device, RTCScene scene, const std::vector<Eigen::Vector3f>& vertices,
                 const std::vector<Tri>& triangles) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size()));
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = vertices[i][k];
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = triangles[i][k];
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return id;
}

/// Appends the 12 triangles of a box (corners from its centre, size and yaw).
void appendBox(const Box3& b, std::vector<Eigen::Vector3f>& v, std::vector<Tri>& t) {
  const auto base = static_cast<unsigned>(v.size());
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  for (int i = 0; i < 8; ++i) {
    const double lx = ((i & 1) ? 0.5 : -0.5) * b.length_m;
    const double ly = ((i & 2) ? 0.5 : -0.5) * b.width_m;
    const double lz = ((i & 4) ? 0.5 : -0.5) * b.height_m;
    v.emplace_back(Eigen::Vector3d(b.center_m.x() + c * lx - s * ly,
                                   b.center_m.y() + s * lx + c * ly, b.center_m.z() + lz)
                       .cast<float>());
  }
  // Faces as corner quads (bit 0 = x, bit 1 = y, bit 2 = z).
  const unsigned q[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                            {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : q) {
    t.push_back({base + f[0], base + f[1], base + f[2]});
    t.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

}  // namespace

void throwOnEmbreeError(RTCDevice device, const char* what) {
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree error ") + std::to_string(static_cast<int>(err)) +
                             " in " + what);
}

InstanceTransform unitBoxTransform(const Box3& b) {
  const float c = static_cast<float>(std::cos(b.yaw_rad)),
              s = static_cast<float>(std::sin(b.yaw_rad));
  const auto L = static_cast<float>(b.length_m), W = static_cast<float>(b.width_m),
             H = static_cast<float>(b.height_m);
  return {c * L,
          s * L,
          0.0f,
          -s * W,
          c * W,
          0.0f,
          0.0f,
          0.0f,
          H,
          static_cast<float>(b.center_m.x()),
          static_cast<float>(b.center_m.y()),
          static_cast<float>(b.center_m.z())};
}

Scene::Scene(const StaticWorld& world) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw std::runtime_error("Embree: rtcNewDevice failed");
  m.static_scene = rtcNewScene(m.device);

  const auto g0 = world.ground_min_m.cast<float>(), g1 = world.ground_max_m.cast<float>();
  const auto gz = static_cast<float>(world.ground_z_m);
  const unsigned ground = addMesh(
      m.device, m.static_scene,
      {{g0.x(), g0.y(), gz}, {g1.x(), g0.y(), gz}, {g1.x(), g1.y(), gz}, {g0.x(), g1.y(), gz}},
      {Tri{0, 1, 2}, Tri{0, 2, 3}});
  std::vector<std::pair<unsigned, std::int32_t>> codes{{ground, kHitGround}};

  std::vector<Eigen::Vector3f> bv;
  std::vector<Tri> bt;
  for (const Building& b : world.buildings) {
    const std::size_t n = b.footprint_m.size();
    if (n < 3) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = b.footprint_m[i];
      const auto& q = b.footprint_m[(i + 1) % n];
      const auto base = static_cast<unsigned>(bv.size());
      const auto z0 = static_cast<float>(b.base_z_m),
                 z1 = static_cast<float>(b.base_z_m + b.height_m);
      bv.emplace_back(float(p.x()), float(p.y()), z0);
      bv.emplace_back(float(q.x()), float(q.y()), z0);
      bv.emplace_back(float(q.x()), float(q.y()), z1);
      bv.emplace_back(float(p.x()), float(p.y()), z1);
      bt.push_back({base, base + 1, base + 2});
      bt.push_back({base, base + 2, base + 3});
    }
  }
  if (!bt.empty()) codes.emplace_back(addMesh(m.device, m.static_scene, bv, bt), kHitBuilding);

  std::vector<Eigen::Vector3f> ov;
  std::vector<Tri> ot;
  for (const Box3& box : world.obstacles) appendBox(box, ov, ot);
  if (!ot.empty()) codes.emplace_back(addMesh(m.device, m.static_scene, ov, ot), kHitObstacle);

  for (const auto& [geom, code] : codes) {
    if (m.static_geom_hit.size() <= geom) m.static_geom_hit.resize(geom + 1, kHitNothing);
    m.static_geom_hit[geom] = code;
  }
  rtcSetSceneBuildQuality(m.static_scene, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(m.static_scene);

  m.unit_box = rtcNewScene(m.device);
  std::vector<Eigen::Vector3f> uv;
  std::vector<Tri> ut;
  Box3 unit;
  unit.length_m = unit.width_m = unit.height_m = 1.0;
  appendBox(unit, uv, ut);
  addMesh(m.device, m.unit_box, uv, ut);
  rtcCommitScene(m.unit_box);

  m.objects = rtcNewScene(m.device);
  rtcSetSceneFlags(m.objects, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(m.objects, RTC_BUILD_QUALITY_LOW);
  rtcCommitScene(m.objects);
  throwOnEmbreeError(m.device, "building the static scene");
}

Scene::~Scene() {
  Impl& m = *impl_;
  if (m.objects) rtcReleaseScene(m.objects);
  if (m.unit_box) rtcReleaseScene(m.unit_box);
  if (m.static_scene) rtcReleaseScene(m.static_scene);
  if (m.device) rtcReleaseDevice(m.device);
}

void Scene::setObjects(const std::vector<SceneObject>& objects) {
  Impl& m = *impl_;
  while (m.pool.size() < objects.size()) {
    RTCGeometry inst = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, m.unit_box);
    rtcSetGeometryTimeStepCount(inst, 2);
    m.pool.push_back(rtcAttachGeometry(m.objects, inst));
    rtcReleaseGeometry(inst);
  }
  objects_ = objects;
  m.object_id.resize(objects.size());
  m.object_yaw_rad.resize(objects.size());
  std::fill(m.instance_object.begin(), m.instance_object.end(), -1);
  for (std::size_t i = 0; i < m.pool.size(); ++i) {
    const unsigned gid = m.pool[i];
    RTCGeometry inst = rtcGetGeometry(m.objects, gid);
    if (i >= objects.size()) {
      rtcDisableGeometry(inst);
      continue;
    }
    const InstanceTransform t0 = unitBoxTransform(objects[i].box_start_world);
    const InstanceTransform t1 = unitBoxTransform(objects[i].box_end_world);
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, t0.data());
    rtcSetGeometryTransform(inst, 1, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, t1.data());
    rtcEnableGeometry(inst);
    rtcCommitGeometry(inst);
    if (m.instance_object.size() <= gid) m.instance_object.resize(gid + 1, -1);
    m.instance_object[gid] = static_cast<int>(i);
    m.object_id[i] = objects[i].id;
    m.object_yaw_rad[i] = objects[i].box_start_world.yaw_rad;
  }
  m.has_objects = !objects.empty();
  rtcCommitScene(m.objects);
  throwOnEmbreeError(m.device, "updating the object instances");
}

}  // namespace slammot::sim
