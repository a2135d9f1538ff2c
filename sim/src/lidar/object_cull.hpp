#pragma once
// Which rays of a packet can reach a moving object at all (private to sim/src/lidar): the objects
// query (motion-blurred instances, a transform interpolated and inverted per ray) is skipped for
// the others. The tests are conservative (bounding spheres with a margin), so they only drop
// queries that would find nothing, and the hits stay the same.

#include <vector>

#include <Eigen/Core>

#include "sim/lidar/scene.hpp"

namespace slammot::sim {

/// A sphere holding an object over the whole sweep (world frame).
struct ObjectSphere {
  Eigen::Vector3f centre;
  float radius = 0;
  Eigen::Vector3f lo, hi;  ///< Corners of a world-axis box holding the object over the sweep.
};

/// An object sphere and box relative to one column's origin.
struct NearObject {
  Eigen::Vector3f v;  ///< Centre minus the column's ray origin.
  float radius = 0;
  Eigen::Vector3f lo, hi;  ///< Box corners minus the column's ray origin.
};

/// Embree interpolates an instance's matrix linearly, so each corner moves on the segment between
/// its start and end places: within half the centre's travel plus the half diagonal of the
/// midpoint, and within the world-axis box around both places.
std::vector<ObjectSphere> sweptSpheres(const std::vector<SceneObject>& objects);

/// A column's ray origin and the half-plane its rays lie in: spanned by `forward` (the column's
/// horizontal direction) and the sensor's up axis, with normal `normal` (a half-plane because
/// validateLidarConfig keeps elevations inside +-89 degrees).
struct ColumnPlane {
  Eigen::Vector3f o, forward, normal;
};

/// The spheres some of `n` columns can reach, relative to columns[0].o, the radii grown by the
/// farthest other origin (a test from that one origin then covers every column's rays).
void nearObjects(const std::vector<ObjectSphere>& spheres, const ColumnPlane* columns, int n,
                 float max_range, std::vector<NearObject>& out);

/// Sets lanes[i] to -1 where ray i of a packet (direction `dir`, static hit or max range `tfar`)
/// can meet one of `near` before tfar, else 0; returns whether any lane can.
bool objectLanes(const float* dir_x, const float* dir_y, const float* dir_z, const float* tfar,
                 const int* valid, const std::vector<NearObject>& near, int* lanes);

}  // namespace slammot::sim
