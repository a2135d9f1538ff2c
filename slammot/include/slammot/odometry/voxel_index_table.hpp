#pragma once
// Flat open-addressing hash table from a packed voxel key to an int32 value: the one hash used by
// downsampling and the local map. Linear probing with backward-shift deletion (no tombstones), so
// a map that loses voxels every scan never degrades.

#include <cmath>
#include <cstdint>
#include <vector>

namespace slammot {

/// Packs integer voxel coordinates (each within +-2^20) into 63 bits.
inline std::uint64_t packVoxelKey(int ix, int iy, int iz) {
  constexpr std::uint64_t kMask = (1ull << 21) - 1;
  constexpr int kOffset = 1 << 20;
  return ((static_cast<std::uint64_t>(ix + kOffset) & kMask) << 42) |
         ((static_cast<std::uint64_t>(iy + kOffset) & kMask) << 21) |
         (static_cast<std::uint64_t>(iz + kOffset) & kMask);
}

/// Voxel coordinate of a scalar coordinate `c` for voxels of edge 1 / inv_voxel.
inline int voxelCoord(float c, float inv_voxel) {
  return static_cast<int>(std::floor(c * inv_voxel));
}

class VoxelIndexTable {
 public:
  static constexpr std::int32_t kAbsent = -1;

  explicit VoxelIndexTable(std::size_t expected_size = 1024);

  /// Value stored under `key`, or kAbsent.
  std::int32_t find(std::uint64_t key) const {
    std::size_t i = slot(key);
    while (true) {
      const std::uint64_t k = keys_[i];
      if (k == key) return values_[i];
      if (k == kEmpty) return kAbsent;
      i = (i + 1) & mask_;
    }
  }
  /// Inserts (key, value) when the key is new and returns `value`; otherwise returns the stored
  /// one.
  std::int32_t findOrInsert(std::uint64_t key, std::int32_t value, bool* inserted) {
    // Load factor at most 1/2 keeps probe chains short.
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    std::size_t i = slot(key);
    while (true) {
      const std::uint64_t k = keys_[i];
      if (k == key) {
        *inserted = false;
        return values_[i];
      }
      if (k == kEmpty) {
        keys_[i] = key;
        values_[i] = value;
        ++size_;
        *inserted = true;
        return value;
      }
      i = (i + 1) & mask_;
    }
  }
  /// Removes `key` if present.
  void erase(std::uint64_t key);
  /// Empties the table, keeping its capacity.
  void clear();
  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~0ull;  // never produced by packVoxelKey (bit 63 clear)

  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void rehash(std::size_t capacity);

  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> values_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

}  // namespace slammot
