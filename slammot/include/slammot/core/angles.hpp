#pragma once
// Angle helpers: wrapping and differences, in radians.

namespace slammot {

/// Wraps to [-pi, pi).
double wrapAngle(double angle_rad);
/// Smallest signed difference a - b, wrapped to [-pi, pi).
double angleDiff(double a_rad, double b_rad);
/// Yaw (rotation about z) of a rotation given as its first column's xy, robust for near-level
/// poses.
double yawFromRotationXY(double r00, double r10);

}  // namespace slammot
