#pragma once
// Shading of one ring packet eight lanes at once with AVX2 (private to sim/src/lidar): the same
// operations in the same order as LidarScanner::shadeColumn, so the same bits, at about half the
// instructions. Compiled for AVX2 by function attribute and taken only where the CPU has it.

#include <vector>

#include "lidar_cast.hpp"

namespace slammot::sim {

/// Whether the CPU (and OS) runs AVX2 code and SLAMMOT_NO_AVX2 is unset.
bool haveAvx2();
/// Whether scans shade with shadePacketAvx2: haveAvx2() and setAvx2Shading(false) was not
/// called.
bool avx2Shading();
/// Turns the AVX2 shading off (or back on where the CPU has it), for tests comparing both paths.
void setAvx2Shading(bool on);

/// Shades ring r's packet into `out` (rays r * kPacket ..): hit code, range, kept flag, return.
void shadePacketAvx2(const ScanConstants& k, const RayHitPacket& rh, int r, const ShadeLanes& lanes,
                     BlockShade& out);

/// objectLanes (object_cull.hpp) on a packet's rays, 8 lanes in one AVX2 register.
bool objectLanesAvx2(const RayHitPacket& rh, const int* valid, const std::vector<NearObject>& near,
                     int* lanes);

}  // namespace slammot::sim
