#include "slammot/odometry/voxel_index_table.hpp"

#include <algorithm>

namespace slammot {

VoxelIndexTable::VoxelIndexTable(std::size_t expected_size) {
  std::size_t capacity = 16;
  while (capacity < 2 * expected_size) capacity *= 2;
  rehash(capacity);
}

void VoxelIndexTable::rehash(std::size_t capacity) {
  std::vector<std::uint64_t> old_keys(capacity, kEmpty);
  std::vector<std::int32_t> old_values(capacity, kAbsent);
  old_keys.swap(keys_);
  old_values.swap(values_);
  mask_ = capacity - 1;
  shift_ = 64;
  for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  size_ = 0;
  for (std::size_t i = 0; i < old_keys.size(); ++i) {
    if (old_keys[i] == kEmpty) continue;
    bool inserted = false;
    findOrInsert(old_keys[i], old_values[i], &inserted);
  }
}

void VoxelIndexTable::erase(std::uint64_t key) {
  std::size_t i = slot(key);
  while (keys_[i] != key) {
    if (keys_[i] == kEmpty) return;
    i = (i + 1) & mask_;
  }
  // Backward-shift deletion: pull later entries of the chain into the hole when their home slot
  // does not lie cyclically in (hole, j].
  std::size_t j = i;
  while (true) {
    j = (j + 1) & mask_;
    if (keys_[j] == kEmpty) break;
    const std::size_t home = slot(keys_[j]);
    const bool home_in_range = i <= j ? (home > i && home <= j) : (home > i || home <= j);
    if (home_in_range) continue;
    keys_[i] = keys_[j];
    values_[i] = values_[j];
    i = j;
  }
  keys_[i] = kEmpty;
  values_[i] = kAbsent;
  --size_;
}

void VoxelIndexTable::clear() {
  std::fill(keys_.begin(), keys_.end(), kEmpty);
  std::fill(values_.begin(), values_.end(), kAbsent);
  size_ = 0;
}

}  // namespace slammot
