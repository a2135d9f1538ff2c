#pragma once
// Two confirmed tracks whose bird's-eye boxes overlap heavily follow one object: solid objects do
// not interpenetrate. The max-mixture association lets both live (each takes the detection in
// turn while the other coasts), and a scorer then matches the object to either, an identity switch
// each time it changes its mind. The pair is merged into the established track.

#include <vector>

#include "slammot/tracking/track.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

/// Merges every confirmed track that duplicates another confirmed track of the same KITTI class
/// (BEV IoU of their current boxes at least the class model's duplicate_min_bev_iou; 0 = off)
/// into it, and returns the indices of the merged-away tracks for deletion. The established
/// track (more hits, then the lower id) keeps its identity; when it coasts this frame and the other
/// was updated, it takes over the other's window and last update (the object is where the
/// detection put it), so an object found again after an occlusion keeps its first identity.
std::vector<std::size_t> mergeDuplicateTracks(const TrackerConfig& config,
                                              std::vector<Track>& tracks);

}  // namespace slammot
