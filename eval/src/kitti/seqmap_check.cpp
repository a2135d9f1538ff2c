#include "eval/kitti/seqmap_check.hpp"

#include "eval/kitti/input_warnings.hpp"
#include "eval/kitti/parse_error.hpp"

namespace slammot::eval {

std::vector<std::string> seqmapLabelMismatches(const std::vector<SeqmapEntry>& entries,
                                               const std::vector<int>& max_gt_frame) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < entries.size() && i < max_gt_frame.size(); ++i) {
    const SeqmapEntry& e = entries[i];
    const int last_label = max_gt_frame[i];
    if (last_label < 0 || e.last_frame == last_label) continue;
    out.push_back("sequence " + e.sequence + ": seqmap frames " + std::to_string(e.first_frame) +
                  ".." + std::to_string(e.last_frame) + " but the labels end at frame " +
                  std::to_string(last_label) +
                  (e.last_frame > last_label
                       ? " (frames without labels would be replayed and scored)"
                       : " (labelled frames would be cut)"));
  }
  return out;
}

void checkSeqmapAgainstLabels(const std::vector<SeqmapEntry>& entries,
                              const std::vector<int>& max_gt_frame, const std::string& source,
                              bool allow) {
  const std::vector<std::string> mismatches = seqmapLabelMismatches(entries, max_gt_frame);
  if (mismatches.empty()) return;
  if (allow) {
    for (const std::string& m : mismatches) warnInput(source + ": " + m);
    return;
  }
  std::string msg = "seqmap disagrees with the labels:";
  for (const std::string& m : mismatches) msg += "\n  " + m;
  msg += "\n  (pass --allow-seqmap-mismatch to replay/score it anyway, with a warning)";
  throw KittiParseError(source, 0, 0, msg);
}

}  // namespace slammot::eval
