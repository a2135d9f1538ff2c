// A walking person's two boxes (issue 20, docs/fidelity.md "Pedestrian boxes"): the body the LiDAR
// hits and the box a KITTI annotator draws around it, which takes in the swing of the arms and
// legs. KITTI's pedestrian labels (label_02, all 21 training sequences, one size per track: 167
// persons) are 0.82 +- 0.23 m long, 0.68 +- 0.15 m wide and 1.74 +- 0.13 m tall; a SUMO person type
// is one slim body (an adult 0.5 x 0.6 x 1.75 m).
#pragma once

#include <cstdint>
#include <string>

#include "slammot/core/box3.hpp"

namespace slammot::sim {

struct PersonBoxes {
  Box3 body;   ///< Ray-cast: the type's body at this person's height, never beyond the label.
  Box3 label;  ///< Ground truth: scored, exported, what the detector emulator's boxes are about.
};

/// The boxes of person `name`: its label size drawn once per person (from `seed` and the name,
/// so the same in every frame and run) from KITTI's per-track distribution, scaled by the type's
/// height over KITTI's mean (a child type gets a child's box); `type_body` is the SUMO type's box
/// at the person's pose. Both boxes share its centre and yaw.
PersonBoxes personBoxes(const Box3& type_body, const std::string& name, std::uint64_t seed);

}  // namespace slammot::sim
