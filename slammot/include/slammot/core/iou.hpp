#pragma once
// Overlap of yawed boxes: exact convex polygon intersection in BEV times the height overlap.

#include "slammot/core/box3.hpp"

namespace slammot {

/// Area of the intersection of the two boxes' BEV rectangles (m^2).
double intersectionAreaBev(const Box3& a, const Box3& b);
/// BEV IoU in [0, 1].
double iouBev(const Box3& a, const Box3& b);
/// 3D IoU in [0, 1]: BEV intersection area times z overlap over the union volume.
double iou3d(const Box3& a, const Box3& b);

}  // namespace slammot
