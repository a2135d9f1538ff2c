#include "eval/metrics/id_recovery.hpp"

#include <algorithm>
#include <stdexcept>

namespace slammot::eval {
namespace {

int matchedTrack(const SequenceMatches& matches, int frame, int gt_id) {
  for (const auto& m : matches[frame])
    if (m.gt_id == gt_id) return m.track_id;
  return -1;
}

/// In the frame and scored there: an ignored object (too few points, out of range) cannot be
/// re-identified, so a gap that ends on one is no test of the tracker.
bool eligible(const MotSequence& seq, int frame, int gt_id) {
  for (const auto& g : seq.frames[frame].gt)
    if (g.id == gt_id) return !g.ignored;
  return false;
}

}  // namespace

IdRecoveryResult evaluateIdRecovery(const MotSequence& seq, const SequenceMatches& matches,
                                    const std::map<int, std::vector<int>>& undetected,
                                    const IdRecoveryConfig& cfg) {
  if (matches.size() != seq.frames.size())
    throw std::invalid_argument("evaluateIdRecovery: matches do not cover sequence '" + seq.name +
                                "'");
  const int n_frames = static_cast<int>(seq.frames.size());
  IdRecoveryResult out;
  for (const auto& [gt_id, frames_in] : undetected) {
    std::vector<int> frames = frames_in;
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    for (std::size_t i = 0; i < frames.size();) {
      std::size_t j = i;
      while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
      const int first = frames[i], last = frames[j];
      const int k = last - first + 1;
      i = j + 1;
      if (first < 1 || last + 1 >= n_frames || first - 1 >= n_frames) continue;
      const int before = matchedTrack(matches, first - 1, gt_id);
      if (before < 0 || !eligible(seq, last + 1, gt_id)) continue;
      int after = -1;
      for (int f = last + 1;
           f < std::min(n_frames, last + 1 + cfg.max_frames_after_gap) && after < 0; ++f)
        after = matchedTrack(matches, f, gt_id);
      IdRecoveryCount& c = out.by_gap[k];
      ++c.gaps;
      ++out.total.gaps;
      if (after == before) {
        ++c.recovered;
        ++out.total.recovered;
      }
    }
  }
  return out;
}

void accumulate(IdRecoveryResult& a, const IdRecoveryResult& b) {
  for (const auto& [k, c] : b.by_gap) {
    a.by_gap[k].gaps += c.gaps;
    a.by_gap[k].recovered += c.recovered;
  }
  a.total.gaps += b.total.gaps;
  a.total.recovered += b.total.recovered;
}

}  // namespace slammot::eval
