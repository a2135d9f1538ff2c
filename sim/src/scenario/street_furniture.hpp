#pragma once
// Street furniture along a network's roads: poles (lamp posts, signs, tree trunks) at a regular
// spacing beside the outermost lane edges, kept clear of every lane (so none stands in a
// junction). Real streets are full of such vertical structure; without it a straight street
// between flat facades is a corridor that constrains LiDAR registration only across the road.

#include <cstdint>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "slammot/core/box3.hpp"
#include "sumo_xml.hpp"

namespace slammot::sim {

/// Poles as boxes standing on `ground_z_m`, positions jittered along the road from the seed.
std::vector<Box3> streetPoles(const NetInfo& net, const StreetFurniture& params, double ground_z_m,
                              std::uint64_t seed);

}  // namespace slammot::sim
