#pragma once
// A seqmap checked against the labels it names: a frame range that ends before the last labelled
// frame cuts the sequence, one that ends after it replays and scores frames that do not exist.

#include <string>
#include <vector>

#include "eval/kitti/kitti_types.hpp"

namespace slammot::eval {

/// One line per sequence whose range [first, last] does not end at its largest labelled frame
/// (max_gt_frame[i], parallel to `entries`; -1 = no labels or an empty label file: not checked).
std::vector<std::string> seqmapLabelMismatches(const std::vector<SeqmapEntry>& entries,
                                               const std::vector<int>& max_gt_frame);

/// Throws KittiParseError("<source>: ...") listing every mismatch, or with `allow` (the
/// --allow-seqmap-mismatch flag) reports each through warnInput.
void checkSeqmapAgainstLabels(const std::vector<SeqmapEntry>& entries,
                              const std::vector<int>& max_gt_frame, const std::string& source,
                              bool allow);

}  // namespace slammot::eval
