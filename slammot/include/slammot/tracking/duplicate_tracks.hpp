#pragma once
// Two confirmed tracks whose bird's-eye boxes overlap heavily follow one object: solid objects do
// not interpenetrate. The max-mixture association lets both live (each takes the detection in
// turn while the other coasts), and a scorer then matches the object to either, an identity switch
// each time it changes its mind. One of the two is ended.

#include <vector>

#include "slammot/tracking/track.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

/// Marks for deletion (returns the indices of) the tracks that duplicate another confirmed track
/// of the same KITTI class: BEV IoU of their current boxes at least the class model's
/// duplicate_min_bev_iou (0 = off). Of a pair, a track that coasts this frame yields to one that
/// was updated; otherwise the one with fewer hits yields (then the younger, the higher id).
std::vector<std::size_t> duplicateTracks(const TrackerConfig& config,
                                         const std::vector<Track>& tracks);

}  // namespace slammot
