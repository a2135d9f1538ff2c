#include "slammot/odometry/voxel_hash_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace slammot {

VoxelHashMap::VoxelHashMap(double voxel_m, int max_points_per_voxel, double min_point_spacing_m)
    : voxel_m_(static_cast<float>(voxel_m)),
      inv_voxel_(static_cast<float>(1.0 / voxel_m)),
      max_per_voxel_(max_points_per_voxel),
      min_spacing_sq_(static_cast<float>(min_point_spacing_m * min_point_spacing_m)),
      table_(1 << 15) {
  if (!(voxel_m > 0.0) || max_points_per_voxel < 1 || max_points_per_voxel > 255) {
    throw std::invalid_argument(
        "VoxelHashMap: voxel_m must be > 0 and max_points_per_voxel in [1, 255]");
  }
}

std::int32_t VoxelHashMap::allocateBlock(std::uint64_t key, const Eigen::Vector3f& anchor) {
  std::int32_t block;
  if (!free_blocks_.empty()) {
    block = free_blocks_.back();
    free_blocks_.pop_back();
  } else {
    block = static_cast<std::int32_t>(counts_.size());
    counts_.push_back(0);
    block_keys_.push_back(key);
    moments_.emplace_back();
    planes_.emplace_back();
    slots_.resize(slots_.size() + static_cast<std::size_t>(max_per_voxel_));
  }
  const std::size_t b = static_cast<std::size_t>(block);
  block_keys_[b] = key;
  moments_[b] = Moments{};
  moments_[b].anchor = anchor;
  planes_[b] = VoxelPlane{};
  return block;
}

void VoxelHashMap::refit(std::size_t b) {
  const Moments& m = moments_[b];
  const float inv_n = 1.0f / static_cast<float>(m.count);
  const Eigen::Vector3f mean = m.sum * inv_n;
  const Eigen::Matrix3f cov = m.sum_outer * inv_n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig;
  eig.computeDirect(cov);
  const Eigen::Vector3f lambda = eig.eigenvalues();  // ascending
  VoxelPlane& plane = planes_[b];
  plane.centroid = m.anchor + mean;
  plane.normal = eig.eigenvectors().col(0);
  // Spread (std) >= 0.1 voxel in two directions, thickness < 1/4 of the smaller spread.
  const float min_spread_sq = 0.01f * voxel_m_ * voxel_m_;
  if (!plane.normal.allFinite() || !lambda.allFinite()) {
    plane.shape = VoxelShape::kScattered;
  } else if (lambda(1) < min_spread_sq) {
    plane.shape = VoxelShape::kLinear;
  } else {
    plane.shape = lambda(0) <= 0.0625f * lambda(1) ? VoxelShape::kPlanar : VoxelShape::kScattered;
  }
}

void VoxelHashMap::accumulate(std::size_t b, const Eigen::Vector3f& sum_rel,
                              const Eigen::Matrix3f& outer_rel, int n) {
  Moments& m = moments_[b];
  m.sum += sum_rel;
  m.sum_outer += outer_rel;
  m.count += n;
  if (m.count >= m.next_refit) {
    refit(b);
    while (m.next_refit <= m.count) m.next_refit *= 2;
  }
}

void VoxelHashMap::addPlaneSamples(const std::vector<Eigen::Vector3f>& points_world) {
  // Sums of a run are taken relative to the run's first point, then shifted to the voxel anchor:
  // sum (p - a) = S + n (f - a), sum (p - a)(p - a)^T = Q + S u^T + u S^T + n u u^T, u = f - a.
  std::uint64_t run_key = ~0ull;
  Eigen::Vector3f first = Eigen::Vector3f::Zero();
  Eigen::Vector3f S = Eigen::Vector3f::Zero();
  Eigen::Matrix3f Q = Eigen::Matrix3f::Zero();
  int n = 0;
  auto flush = [&]() {
    if (n == 0) return;
    const std::int32_t block = table_.find(run_key);
    if (block != VoxelIndexTable::kAbsent) {
      const std::size_t b = static_cast<std::size_t>(block);
      const Eigen::Vector3f u = first - moments_[b].anchor;
      const Eigen::Vector3f Su = S + static_cast<float>(n) * u;
      const Eigen::Matrix3f Qu =
          Q + S * u.transpose() + u * S.transpose() + static_cast<float>(n) * u * u.transpose();
      accumulate(b, Su, Qu, n);
    }
    n = 0;
  };
  for (const Eigen::Vector3f& p : points_world) {
    if (!p.allFinite()) continue;
    const std::uint64_t key =
        packVoxelKey(voxelCoord(p.x(), inv_voxel_), voxelCoord(p.y(), inv_voxel_),
                     voxelCoord(p.z(), inv_voxel_));
    if (key != run_key) {
      flush();
      run_key = key;
      first = p;
      S.setZero();
      Q.setZero();
    }
    const Eigen::Vector3f d = p - first;
    S += d;
    Q.noalias() += d * d.transpose();
    ++n;
  }
  flush();
}

void VoxelHashMap::addPoints(const std::vector<Eigen::Vector3f>& points_world, bool update_planes) {
  for (const Eigen::Vector3f& p : points_world) {
    if (!p.allFinite()) continue;
    const std::uint64_t key =
        packVoxelKey(voxelCoord(p.x(), inv_voxel_), voxelCoord(p.y(), inv_voxel_),
                     voxelCoord(p.z(), inv_voxel_));
    std::int32_t block = table_.find(key);
    if (block == VoxelIndexTable::kAbsent) {
      block = allocateBlock(key, p);
      bool inserted = false;
      table_.findOrInsert(key, block, &inserted);
    }
    const std::size_t b = static_cast<std::size_t>(block);
    if (update_planes) {
      const Eigen::Vector3f d = p - moments_[b].anchor;
      accumulate(b, d, d * d.transpose(), 1);
    }
    const int n = counts_[b];
    if (n >= max_per_voxel_) continue;
    const Eigen::Vector3f* base = &slots_[b * static_cast<std::size_t>(max_per_voxel_)];
    bool too_close = false;
    for (int k = 0; k < n && !too_close; ++k)
      too_close = (base[k] - p).squaredNorm() < min_spacing_sq_;
    if (too_close) continue;
    slots_[b * static_cast<std::size_t>(max_per_voxel_) + static_cast<std::size_t>(n)] = p;
    counts_[b] = static_cast<std::uint8_t>(n + 1);
    ++num_points_;
  }
}

void VoxelHashMap::removeFarFrom(const Eigen::Vector3d& center_world, double max_distance_m) {
  const Eigen::Vector3f c = center_world.cast<float>();
  const float max_sq = static_cast<float>(max_distance_m * max_distance_m);
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    if (counts_[b] == 0) continue;
    if ((slots_[b * static_cast<std::size_t>(max_per_voxel_)] - c).squaredNorm() <= max_sq)
      continue;
    table_.erase(block_keys_[b]);
    num_points_ -= counts_[b];
    counts_[b] = 0;
    free_blocks_.push_back(static_cast<std::int32_t>(b));
  }
}

namespace {

// The 27 neighbour offsets, nearest first (self, faces, edges, corners), so that the pruning
// below skips most of them once a close point is found.
struct Offsets {
  int d[27][3];
  Offsets() {
    int n = 0;
    for (int order = 0; order <= 3; ++order) {
      for (int x = -1; x <= 1; ++x) {
        for (int y = -1; y <= 1; ++y) {
          for (int z = -1; z <= 1; ++z) {
            if (std::abs(x) + std::abs(y) + std::abs(z) != order) continue;
            d[n][0] = x, d[n][1] = y, d[n][2] = z;
            ++n;
          }
        }
      }
    }
  }
};
const Offsets kOffsets;

}  // namespace

bool VoxelHashMap::nearest(const Eigen::Vector3f& query, float max_distance_m,
                           MapNeighbor* neighbor) const {
  const float r = std::min(max_distance_m, voxel_m_);
  int c[3];
  int lo[3];
  int hi[3];
  float below[3];  // squared distance from the query to its voxel's lower / upper face, per axis
  float above[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = voxelCoord(query[a], inv_voxel_);
    lo[a] = voxelCoord(query[a] - r, inv_voxel_) - c[a];
    hi[a] = voxelCoord(query[a] + r, inv_voxel_) - c[a];
    const float face_lo = query[a] - static_cast<float>(c[a]) * voxel_m_;
    const float face_hi = voxel_m_ - face_lo;
    below[a] = face_lo * face_lo;
    above[a] = face_hi * face_hi;
  }
  float best = max_distance_m * max_distance_m;
  const Eigen::Vector3f* best_point = nullptr;
  std::size_t best_block = 0;
  for (const auto& d : kOffsets.d) {
    // Lower bound of the distance to any point in that voxel.
    float bound = 0.0f;
    bool in_range = true;
    for (int a = 0; a < 3; ++a) {
      if (d[a] < lo[a] || d[a] > hi[a]) in_range = false;
      bound += d[a] < 0 ? below[a] : (d[a] > 0 ? above[a] : 0.0f);
    }
    if (!in_range || bound >= best) continue;
    const std::int32_t block = table_.find(packVoxelKey(c[0] + d[0], c[1] + d[1], c[2] + d[2]));
    if (block == VoxelIndexTable::kAbsent) continue;
    const std::size_t b = static_cast<std::size_t>(block);
    const Eigen::Vector3f* base = &slots_[b * static_cast<std::size_t>(max_per_voxel_)];
    const int n = counts_[b];
    for (int k = 0; k < n; ++k) {
      const float dist = (base[k] - query).squaredNorm();
      if (dist < best) {
        best = dist;
        best_point = base + k;
        best_block = b;
      }
    }
  }
  if (best_point == nullptr) return false;
  neighbor->point = *best_point;
  neighbor->squared_distance = best;
  neighbor->plane = &planes_[best_block];
  return true;
}

std::vector<Eigen::Vector3f> VoxelHashMap::points() const {
  std::vector<Eigen::Vector3f> out;
  out.reserve(num_points_);
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    const Eigen::Vector3f* base = &slots_[b * static_cast<std::size_t>(max_per_voxel_)];
    out.insert(out.end(), base, base + counts_[b]);
  }
  return out;
}

void VoxelHashMap::clear() {
  table_.clear();
  slots_.clear();
  counts_.clear();
  block_keys_.clear();
  moments_.clear();
  planes_.clear();
  free_blocks_.clear();
  num_points_ = 0;
}

}  // namespace slammot
