#include "eval/metrics/recall_sweep.hpp"

#include <algorithm>
#include <functional>
#include <unordered_map>

namespace slammot::eval {
namespace {

// What AB3DMOT's evaluator carries from one evaluation call to the next, because it mutates its
// loaded boxes: each call re-averages the (already averaged) scores per track id, in file order,
// and writes the mean back (so the mean drifts by rounding from call to call, and the track that
// defines a threshold can fall just below it), and a box once matched stays "valid", so it is
// never again ignored as a DontCare/neighbour/too-small box when unmatched.
struct SweepState {
  std::vector<std::vector<std::vector<double>>> score;       // [seq][frame][track]
  std::vector<std::vector<std::vector<char>>> ever_matched;  // [seq][frame][track]
};

struct CallResult {
  ClearMotResult combined;
  std::vector<double> tp_scores;  ///< Current mean score of the track of every match.
};

SweepState initialState(const std::vector<MotSequence>& seqs) {
  SweepState st;
  for (const auto& seq : seqs) {
    auto& sc = st.score.emplace_back();
    auto& em = st.ever_matched.emplace_back();
    for (const auto& f : seq.frames) {
      auto& fs = sc.emplace_back();
      for (const auto& t : f.tracks) fs.push_back(t.score);
      em.emplace_back(f.tracks.size(), 0);
    }
  }
  return st;
}

CallResult runCall(const std::vector<MotSequence>& seqs, SweepState& st, double threshold,
                   const RecallSweepConfig& cfg) {
  CallResult out;
  std::vector<ClearMotResult> parts;
  for (std::size_t s = 0; s < seqs.size(); ++s) {
    const MotSequence& seq = seqs[s];
    std::unordered_map<int, std::pair<double, long>> acc;  // sequential sum, as Python's sum()
    for (std::size_t f = 0; f < seq.frames.size(); ++f)
      for (std::size_t t = 0; t < seq.frames[f].tracks.size(); ++t) {
        auto& a = acc[seq.frames[f].tracks[t].id];
        a.first += st.score[s][f][t];
        ++a.second;
      }
    std::unordered_map<int, double> mean;
    for (const auto& [id, a] : acc) mean[id] = a.first / static_cast<double>(a.second);

    MotSequence work = seq;
    std::vector<std::vector<char>> keep(seq.frames.size());
    for (std::size_t f = 0; f < seq.frames.size(); ++f)
      for (std::size_t t = 0; t < seq.frames[f].tracks.size(); ++t) {
        MotTrackObject& tr = work.frames[f].tracks[t];
        const double m = mean.at(tr.id);
        if (cfg.reproduce_devkit_state) {
          st.score[s][f][t] = m;
          if (st.ever_matched[s][f][t]) tr.ignorable = false;
        }
        tr.score = m;
        keep[f].push_back(m < threshold ? 0 : 1);
      }
    const MotSequence kept = selectTracks(work, keep);
    SequenceMatches matches;
    parts.push_back(evaluateClearMot(kept, cfg.clear, &matches));
    for (std::size_t f = 0; f < matches.size(); ++f)
      for (const auto& m : matches[f]) {
        out.tp_scores.push_back(mean.at(m.track_id));
        const auto& tracks = seq.frames[f].tracks;
        for (std::size_t t = 0; t < tracks.size(); ++t)
          if (tracks[t].id == m.track_id) st.ever_matched[s][f][t] = 1;
      }
  }
  out.combined = combineClearMot(parts);
  return out;
}

}  // namespace

void recallThresholds(std::vector<double> scores, long num_gt, int num_sample_points,
                      std::vector<double>& thresholds, std::vector<double>& recalls) {
  thresholds.clear();
  recalls.clear();
  if (num_gt <= 0) return;
  std::sort(scores.begin(), scores.end(), std::greater<>());
  const double step = 1.0 / (num_sample_points - 1.0);
  double current = 0.0;
  const auto n = scores.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double left = static_cast<double>(i + 1) / static_cast<double>(num_gt);
    const double right =
        i + 1 < n ? static_cast<double>(i + 2) / static_cast<double>(num_gt) : left;
    // Skip scores until the next one would overshoot the current grid recall more than this one.
    if (right - current < current - left && i + 1 < n) continue;
    thresholds.push_back(scores[i]);
    recalls.push_back(current);
    current += step;
  }
  if (!thresholds.empty()) {  // the first stands for recall 0
    thresholds.erase(thresholds.begin());
    recalls.erase(recalls.begin());
  }
}

RecallSweepResult evaluateRecallSweep(const std::vector<MotSequence>& seqs,
                                      const RecallSweepConfig& config) {
  RecallSweepResult out;
  SweepState state = initialState(seqs);
  constexpr double kNoThreshold = -10000.0;
  const CallResult all = runCall(seqs, state, kNoThreshold, config);
  out.all_boxes = all.combined;

  std::vector<double> thresholds, recalls;
  recallThresholds(all.tp_scores, out.all_boxes.tp + out.all_boxes.fn, config.num_sample_points,
                   thresholds, recalls);
  double best_mota = 0.0;
  double smota_sum = 0.0, mota_sum = 0.0, motp_sum = 0.0;
  for (std::size_t k = 0; k < thresholds.size(); ++k) {
    const ClearMotResult r = runCall(seqs, state, thresholds[k], config).combined;
    const double n_gt = static_cast<double>(r.num_gt);
    const double rec = recalls[k];
    // sMOTA (AB3DMOT Eq. 5): MOTA rescaled so that recall `rec` at best scores 1.
    const double smota =
        n_gt > 0
            ? std::clamp(1.0 - (static_cast<double>(r.fn + r.fp + r.idsw) - (1.0 - rec) * n_gt) /
                                   (rec * n_gt),
                         0.0, 1.0)
            : 0.0;
    out.points.push_back({thresholds[k], rec, smota, r.mota, r.motp});
    smota_sum += smota;
    mota_sum += r.mota;
    motp_sum += r.motp;
    if (r.mota > best_mota) {
      best_mota = r.mota;
      out.best_threshold = thresholds[k];
    }
  }
  const double n_points = config.num_sample_points - 1.0;
  out.samota = smota_sum / n_points;
  out.amota = mota_sum / n_points;
  out.amotp = motp_sum / n_points;
  out.best = runCall(seqs, state, out.best_threshold, config).combined;
  return out;
}

}  // namespace slammot::eval
