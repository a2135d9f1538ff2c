#include "object_cull.hpp"

#include <algorithm>
#include <cmath>

#include "lidar_cast.hpp"

namespace slammot::sim {
namespace {

/// Covers float rounding in the tests below (coordinates of a few hundred metres) many times over.
constexpr float kMargin_m = 0.1f;

}  // namespace

std::vector<ObjectSphere> sweptSpheres(const std::vector<SceneObject>& objects) {
  std::vector<ObjectSphere> spheres;
  spheres.reserve(objects.size());
  for (const SceneObject& o : objects) {
    const Box3 &a = o.box_start_world, &b = o.box_end_world;
    const double half_diag = 0.5 * std::max(a.size_m().norm(), b.size_m().norm());
    const double travel = 0.5 * (b.center_m - a.center_m).norm();
    spheres.push_back({(0.5 * (a.center_m + b.center_m)).cast<float>(),
                       static_cast<float>(half_diag + travel) + kMargin_m});
  }
  return spheres;
}

void nearObjects(const std::vector<ObjectSphere>& spheres, const ColumnPlane* columns, int n,
                 float max_range, std::vector<NearObject>& out) {
  out.clear();
  const Eigen::Vector3f o0 = columns[0].o;
  float spread = 0.0f;
  for (int i = 1; i < n; ++i) spread = std::max(spread, (columns[i].o - o0).norm());
  for (const ObjectSphere& s : spheres) {
    bool reach = false;
    for (int i = 0; i < n && !reach; ++i) {
      const Eigen::Vector3f v = s.centre - columns[i].o;
      reach = std::abs(v.dot(columns[i].normal)) <= s.radius &&
              v.dot(columns[i].forward) >= -s.radius && v.norm() - s.radius <= max_range;
    }
    if (reach) out.push_back({s.centre - o0, s.radius + spread});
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
