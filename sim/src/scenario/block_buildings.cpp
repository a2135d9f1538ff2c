#include "block_buildings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "lane_geometry.hpp"

namespace slammot::sim {

std::vector<Building> blockBuildings(const NetInfo& net, const BlockBuildings& params,
                                     std::uint64_t seed) {
  std::vector<Building> out;
  if (!params.enabled) return out;
  const Eigen::Vector2d lo = net.boundary_min_m, hi = net.boundary_max_m;
  const double cell = params.cell_m;
  const int nx = static_cast<int>(std::floor((hi.x() - lo.x()) / cell));
  const int ny = static_cast<int>(std::floor((hi.y() - lo.y()) / cell));
  if (nx <= 0 || ny <= 0) return out;

  auto built = [&](int ix, int iy) {
    const Eigen::Vector2d p = lo + cell * Eigen::Vector2d(ix + 0.5, iy + 0.5);
    return laneClearance(p, net) >= params.setback_m + 0.5 * cell;
  };

  // Runs of built cells per row, merged with identical runs of the rows above into rectangles.
  struct Open {
    int y0;
  };
  std::map<std::pair<int, int>, Open> open;  // (x0, x1) -> first row
  std::vector<std::array<int, 4>> rects;     // x0, x1, y0, y1 (cells, half-open)
  for (int iy = 0; iy <= ny; ++iy) {
    std::map<std::pair<int, int>, Open> next;
    if (iy < ny) {
      int ix = 0;
      while (ix < nx) {
        if (!built(ix, iy)) {
          ++ix;
          continue;
        }
        const int x0 = ix;
        while (ix < nx && built(ix, iy)) ++ix;
        const auto key = std::make_pair(x0, ix);
        auto it = open.find(key);
        next[key] = it != open.end() ? it->second : Open{iy};
      }
    }
    for (const auto& [key, o] : open)
      if (!next.count(key)) rects.push_back({key.first, key.second, o.y0, iy});
    open = std::move(next);
  }

  std::mt19937_64 rng(seed ^ 0xB10C5ull);
  std::uniform_real_distribution<double> height(params.min_height_m, params.max_height_m);
  std::uniform_real_distribution<double> inset(0.3, params.lot_max_inset_m);
  auto add = [&](double x0, double y0, double x1, double y1) {
    Building b;
    b.footprint_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    b.height_m = height(rng);
    out.push_back(std::move(b));
  };
  for (const auto& r : rects) {
    const double x0 = lo.x() + cell * r[0], x1 = lo.x() + cell * r[1];
    const double y0 = lo.y() + cell * r[2], y1 = lo.y() + cell * r[3];
    if ((x1 - x0) * (y1 - y0) < params.min_area_m2) continue;
    if (params.lot_length_m <= 0.0) {
      add(x0, y0, x1, y1);
      continue;
    }
    // Lots along both axes of the block, each inset on every side: steps and gaps in the facade.
    const int nx_lots = std::max(1, static_cast<int>(std::lround((x1 - x0) / params.lot_length_m)));
    const int ny_lots = std::max(1, static_cast<int>(std::lround((y1 - y0) / params.lot_length_m)));
    const double lx = (x1 - x0) / nx_lots, ly = (y1 - y0) / ny_lots;
    for (int i = 0; i < nx_lots; ++i) {
      for (int j = 0; j < ny_lots; ++j) {
        const double a = inset(rng), b = inset(rng), c = inset(rng), d = inset(rng);
        const double lx0 = x0 + i * lx + a, lx1 = x0 + (i + 1) * lx - b;
        const double ly0 = y0 + j * ly + c, ly1 = y0 + (j + 1) * ly - d;
        if (lx1 - lx0 < 2.0 || ly1 - ly0 < 2.0) continue;
        add(lx0, ly0, lx1, ly1);
      }
    }
  }
  return out;
}

}  // namespace slammot::sim
