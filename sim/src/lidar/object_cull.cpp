#include "object_cull.hpp"

#include <algorithm>
#include <cmath>

#include "lidar_cast.hpp"

namespace slammot::sim {
namespace {

/// Covers float rounding in the tests below (coordinates of a few hundred metres) many times over.
constexpr float kMargin_m = 0.1f;

/// Half the world-axis extent of a box turned by its yaw.
Eigen::Vector3d halfExtent(const Box3& b) {
  const double c = std::abs(std::cos(b.yaw_rad)), s = std::abs(std::sin(b.yaw_rad));
  return 0.5 * Eigen::Vector3d(c * b.length_m + s * b.width_m, s * b.length_m + c * b.width_m,
                               b.height_m);
}

}  // namespace

std::vector<ObjectSphere> sweptSpheres(const std::vector<SceneObject>& objects) {
  std::vector<ObjectSphere> spheres;
  spheres.reserve(objects.size());
  for (const SceneObject& o : objects) {
    const Box3 &a = o.box_start_world, &b = o.box_end_world;
    const double half_diag = 0.5 * std::max(a.size_m().norm(), b.size_m().norm());
    const double travel = 0.5 * (b.center_m - a.center_m).norm();
    const Eigen::Vector3d ea = halfExtent(a), eb = halfExtent(b);
    const Eigen::Vector3f margin = Eigen::Vector3f::Constant(kMargin_m);
    spheres.push_back({(0.5 * (a.center_m + b.center_m)).cast<float>(),
                       static_cast<float>(half_diag + travel) + kMargin_m,
                       (a.center_m - ea).cwiseMin(b.center_m - eb).cast<float>() - margin,
                       (a.center_m + ea).cwiseMax(b.center_m + eb).cast<float>() + margin});
  }
  return spheres;
}

void nearObjects(const std::vector<ObjectSphere>& spheres, const ColumnPlane* columns, int n,
                 float max_range, std::vector<NearObject>& out) {
  out.clear();
  const Eigen::Vector3f o0 = columns[0].o;
  // One test per object from the middle column instead of one per column: a sphere some column i
  // reaches is within r of i's half-plane, so within r + |v_i| s + d of the middle one's, where s
  // bounds |n_i - n_m| and |f_i - f_m| (>= the sine of the angle between the planes) and d the
  // distance between the origins (|v_i| <= |v_m| + d).
  const ColumnPlane& mid = columns[n / 2];
  float spread = 0.0f, d = 0.0f, s = 0.0f;
  for (int i = 0; i < n; ++i) {
    spread = std::max(spread, (columns[i].o - o0).norm());
    d = std::max(d, (columns[i].o - mid.o).norm());
    s = std::max(s, std::max((columns[i].normal - mid.normal).norm(),
                             (columns[i].forward - mid.forward).norm()));
  }
  for (const ObjectSphere& sphere : spheres) {
    const Eigen::Vector3f v = sphere.centre - mid.o;
    const float dist = v.norm();
    const float slack = sphere.radius + (dist + d) * s + d;
    if (std::abs(v.dot(mid.normal)) <= slack && v.dot(mid.forward) >= -slack &&
        dist - sphere.radius - d <= max_range)
      out.push_back({sphere.centre - o0, sphere.radius + spread,
                     sphere.lo - o0 - Eigen::Vector3f::Constant(spread),
                     sphere.hi - o0 + Eigen::Vector3f::Constant(spread)});
  }
}

bool objectLanes(const float* dir_x, const float* dir_y, const float* dir_z, const float* tfar,
                 const int* valid, const std::vector<NearObject>& near, int* lanes) {
  using Lanes = Eigen::Array<float, kPacket, 1>;  // SIMD over the lanes
  const Eigen::Map<const Lanes> x(dir_x), y(dir_y), z(dir_z), t(tfar);
  // Per lane the smallest over objects of max(entry - tfar, squared distance to the line - r^2):
  // <= 0 where some object is reached. Directions are unit up to rounding, which the margin
  // covers: entry no earlier than v.u - r, distance to the line |v x u|.
  Lanes worst = Lanes::Constant(1.0f);
  for (const NearObject& s : near) {
    const Lanes entry = s.v.x() * x + s.v.y() * y + s.v.z() * z - s.radius;
    const Lanes cx = s.v.y() * z - s.v.z() * y, cy = s.v.z() * x - s.v.x() * z,
                cz = s.v.x() * y - s.v.y() * x;
    const Lanes miss = (cx * cx + cy * cy + cz * cz - s.radius * s.radius).max(entry - t);
    worst = worst.min(miss);
  }
  int any = 0;
  for (int i = 0; i < kPacket; ++i) {
    lanes[i] = worst[i] <= 0.0f ? valid[i] : 0;
    any |= lanes[i];
  }
  return any != 0;
}

}  // namespace slammot::sim
