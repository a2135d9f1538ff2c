#pragma once
// Buildings generated in the blocks between a network's edges: the net boundary is rasterised,
// cells farther than lane half-width + setback from every lane are built on, and the built cells
// are merged into rectangles (one per block on grid-like nets).

#include <cstdint>
#include <vector>

#include "sim/lidar/static_world.hpp"
#include "sim/scenario/scenario.hpp"
#include "sumo_xml.hpp"

namespace slammot::sim {

std::vector<Building> blockBuildings(const NetInfo& net, const BlockBuildings& params,
                                     std::uint64_t seed);

}  // namespace slammot::sim
