#include "street_furniture.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "lane_geometry.hpp"

namespace slammot::sim {

std::vector<Box3> streetPoles(const NetInfo& net, const StreetFurniture& params, double ground_z_m,
                              std::uint64_t seed) {
  std::vector<Box3> out;
  if (!params.enabled) return out;
  std::mt19937_64 rng(seed ^ 0x5EE7F00Dull);
  std::uniform_real_distribution<double> jitter(-params.spacing_jitter_m, params.spacing_jitter_m);
  std::vector<Eigen::Vector2d> placed;
  const double min_gap = 0.5 * params.pole_spacing_m;
  for (const LaneShape& lane : net.lanes) {
    for (std::size_t i = 0; i + 1 < lane.points_m.size(); ++i) {
      const Eigen::Vector2d a = lane.points_m[i], b = lane.points_m[i + 1];
      const double len = (b - a).norm();
      if (len < 1e-6) continue;
      const Eigen::Vector2d dir = (b - a) / len;
      const Eigen::Vector2d normal(-dir.y(), dir.x());
      const double offset = 0.5 * lane.width_m + params.curb_offset_m;
      for (double s = 0.5 * params.pole_spacing_m; s < len; s += params.pole_spacing_m) {
        for (const double side : {1.0, -1.0}) {
          const Eigen::Vector2d p =
              a + std::clamp(s + jitter(rng), 0.0, len) * dir + side * offset * normal;
          // Beside the outermost lane only, and never where a pole already stands.
          if (laneClearance(p, net) < params.curb_offset_m - 0.05) continue;
          const bool crowded =
              std::any_of(placed.begin(), placed.end(),
                          [&](const Eigen::Vector2d& q) { return (q - p).norm() < min_gap; });
          if (crowded) continue;
          placed.push_back(p);
          Box3 box;
          box.center_m = {p.x(), p.y(), ground_z_m + 0.5 * params.pole_height_m};
          box.length_m = params.pole_width_m;
          box.width_m = params.pole_width_m;
          box.height_m = params.pole_height_m;
          box.yaw_rad = std::atan2(dir.y(), dir.x());
          out.push_back(box);
        }
      }
    }
  }
  return out;
}

}  // namespace slammot::sim
