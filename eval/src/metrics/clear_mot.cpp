#include "eval/metrics/clear_mot.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

#include "eval/metrics/hungarian.hpp"

namespace slammot::eval {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double safeDiv(double num, double den) { return num / std::max(1.0, den); }

struct GtTrajectory {
  std::vector<int> track;     ///< Matched track id per frame the GT exists in, -1 if none.
  std::vector<char> ignored;  ///< Whether that frame's GT box was ignored.
};

// The devkit's trajectory pass: IDSW, FRAG and MT/PT/ML from each GT's per-frame track ids.
void scoreTrajectory(const GtTrajectory& tr, ClearMotResult& res) {
  const auto& g = tr.track;
  const auto& ign = tr.ignored;
  const auto n = static_cast<int>(g.size());
  if (std::all_of(ign.begin(), ign.end(), [](char c) { return c != 0; })) return;
  if (std::all_of(g.begin(), g.end(), [](int id) { return id == -1; })) {
    ++res.ml;
    return;
  }
  int last_id = g[0];
  int tracked = g[0] >= 0 ? 1 : 0;  // the devkit counts the first frame even when ignored
  for (int f = 1; f < n; ++f) {
    if (ign[f]) {
      last_id = -1;
      continue;
    }
    if (last_id != g[f] && last_id != -1 && g[f] != -1 && g[f - 1] != -1) ++res.idsw;
    if (f < n - 1 && g[f - 1] != g[f] && last_id != -1 && g[f] != -1 && g[f + 1] != -1) ++res.frag;
    if (g[f] != -1) {
      ++tracked;
      last_id = g[f];
    }
  }
  if (n > 1 && g[n - 2] != g[n - 1] && last_id != -1 && g[n - 1] != -1 && !ign[n - 1]) ++res.frag;
  const long n_ignored = std::count_if(ign.begin(), ign.end(), [](char c) { return c != 0; });
  const double ratio = tracked / static_cast<double>(n - n_ignored);
  if (ratio > 0.8)
    ++res.mt;
  else if (ratio < 0.2)
    ++res.ml;
  else
    ++res.pt;
}

ClearMotResult evaluateDevkit(const MotSequence& seq, const ClearMotConfig& cfg,
                              SequenceMatches* matches) {
  ClearMotResult res;
  res.num_frames = static_cast<long>(seq.frames.size());
  std::map<int, GtTrajectory> trajectories;
  const double max_cost = 1.0 - cfg.threshold;
  for (std::size_t f = 0; f < seq.frames.size(); ++f) {
    const MotFrame& frame = seq.frames[f];
    const auto n_gt = static_cast<int>(frame.gt.size());
    const auto n_tr = static_cast<int>(frame.tracks.size());
    // Gated pairs cost more than any set of valid ones: maximum matches first, then max overlap.
    const double gate_cost = static_cast<double>(std::max(n_gt, n_tr) + 1);
    Eigen::MatrixXd cost(n_gt, n_tr);
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> valid(n_gt, n_tr);
    for (int g = 0; g < n_gt; ++g)
      for (int t = 0; t < n_tr; ++t) {
        const double c = 1.0 - frame.similarity(g, t);
        valid(g, t) = c <= max_cost;
        cost(g, t) = valid(g, t) ? c : gate_cost;
      }
    const std::vector<int> col = solveAssignment(cost);
    std::vector<char> track_matched(n_tr, 0);
    if (matches) matches->emplace_back();
    for (int g = 0; g < n_gt; ++g) {
      const MotGtObject& gt = frame.gt[g];
      GtTrajectory& tr = trajectories[gt.id];
      tr.ignored.push_back(gt.ignored ? 1 : 0);
      if (col[g] >= 0 && valid(g, col[g])) {
        const int t = col[g];
        track_matched[t] = 1;
        tr.track.push_back(frame.tracks[t].id);
        ++res.tp;
        res.similarity_sum += frame.similarity(g, t);
        if (gt.ignored) ++res.tp_ignored;
        if (matches) matches->back().push_back({gt.id, frame.tracks[t].id, frame.similarity(g, t)});
      } else {
        tr.track.push_back(-1);
        if (gt.ignored)
          ++res.fn_ignored;
        else
          ++res.fn;
      }
      if (!gt.ignored) ++res.num_gt;
    }
    for (int t = 0; t < n_tr; ++t)
      if (!track_matched[t] && !frame.tracks[t].ignorable) ++res.fp;
  }
  for (const auto& [id, tr] : trajectories) scoreTrajectory(tr, res);
  res.finalize();
  return res;
}

ClearMotResult evaluateTrackEval(const MotSequence& raw, const ClearMotConfig& cfg,
                                 SequenceMatches* matches) {
  const MotSequence seq = removeIgnored(raw, cfg.ignore_match_threshold);
  ClearMotResult res;
  res.num_frames = static_cast<long>(seq.frames.size());
  std::unordered_map<int, int> gt_index;
  for (const auto& frame : seq.frames)
    for (const auto& g : frame.gt) gt_index.emplace(g.id, static_cast<int>(gt_index.size()));
  const auto n_ids = gt_index.size();
  std::vector<long> present(n_ids, 0), matched(n_ids, 0), frag_count(n_ids, 0);
  // IDSW looks back to the last match at any time; matching only to the previous frame's.
  std::vector<int> prev_track(n_ids, 0), prev_step_track(n_ids, 0);
  std::vector<char> has_prev(n_ids, 0), has_prev_step(n_ids, 0);

  for (const MotFrame& frame : seq.frames) {
    if (matches) matches->emplace_back();
    const auto n_gt = static_cast<int>(frame.gt.size());
    const auto n_tr = static_cast<int>(frame.tracks.size());
    if (n_gt == 0) {
      res.fp += n_tr;
      continue;
    }
    if (n_tr == 0) {
      res.fn += n_gt;
      for (const auto& g : frame.gt) ++present[gt_index.at(g.id)];
      continue;
    }
    Eigen::MatrixXd score(n_gt, n_tr);
    for (int g = 0; g < n_gt; ++g) {
      const int gi = gt_index.at(frame.gt[g].id);
      for (int t = 0; t < n_tr; ++t) {
        const double s = frame.similarity(g, t);
        const bool continues = has_prev_step[gi] && prev_step_track[gi] == frame.tracks[t].id;
        score(g, t) = s < cfg.threshold - kEps ? 0.0 : (continues ? 1000.0 : 0.0) + s;
      }
    }
    const std::vector<int> col = solveAssignment(-score);
    std::vector<int> matched_gi, matched_track;
    for (int g = 0; g < n_gt; ++g) {
      if (col[g] < 0 || score(g, col[g]) <= kEps) continue;
      const int gi = gt_index.at(frame.gt[g].id);
      const int tid = frame.tracks[col[g]].id;
      if (has_prev[gi] && prev_track[gi] != tid) ++res.idsw;
      matched_gi.push_back(gi);
      matched_track.push_back(tid);
      res.similarity_sum += frame.similarity(g, col[g]);
      if (matches) matches->back().push_back({frame.gt[g].id, tid, frame.similarity(g, col[g])});
    }
    for (const auto& g : frame.gt) ++present[gt_index.at(g.id)];
    const std::vector<char> was_tracked = has_prev_step;
    std::fill(has_prev_step.begin(), has_prev_step.end(), 0);
    for (std::size_t k = 0; k < matched_gi.size(); ++k) {
      const int gi = matched_gi[k];
      ++matched[gi];
      prev_track[gi] = matched_track[k];
      has_prev[gi] = 1;
      prev_step_track[gi] = matched_track[k];
      has_prev_step[gi] = 1;
      if (!was_tracked[gi]) ++frag_count[gi];
    }
    const auto n_matches = static_cast<long>(matched_gi.size());
    res.tp += n_matches;
    res.fn += n_gt - n_matches;
    res.fp += n_tr - n_matches;
  }
  for (std::size_t i = 0; i < n_ids; ++i) {
    if (frag_count[i] > 0) res.frag += frag_count[i] - 1;
    if (present[i] == 0) continue;
    const double ratio = static_cast<double>(matched[i]) / static_cast<double>(present[i]);
    if (ratio > 0.8)
      ++res.mt;
    else if (ratio >= 0.2)
      ++res.pt;
    else
      ++res.ml;
  }
  res.num_gt = res.tp + res.fn;
  res.finalize();
  return res;
}

}  // namespace

void ClearMotResult::finalize() {
  mota = 1.0 - safeDiv(static_cast<double>(fn + fp + idsw), static_cast<double>(num_gt));
  moda = 1.0 - safeDiv(static_cast<double>(fn + fp), static_cast<double>(num_gt));
  motp = safeDiv(similarity_sum, static_cast<double>(tp));
  recall = safeDiv(static_cast<double>(tp), static_cast<double>(tp + fn));
  precision = safeDiv(static_cast<double>(tp), static_cast<double>(tp + fp));
  f1 = safeDiv(static_cast<double>(tp), tp + 0.5 * static_cast<double>(fn + fp));
  const auto n_traj = static_cast<double>(mt + pt + ml);
  mt_ratio = safeDiv(static_cast<double>(mt), n_traj);
  pt_ratio = safeDiv(static_cast<double>(pt), n_traj);
  ml_ratio = safeDiv(static_cast<double>(ml), n_traj);
}

ClearMotResult evaluateClearMot(const MotSequence& sequence, const ClearMotConfig& config,
                                SequenceMatches* matches) {
  validateSequence(sequence);
  if (matches) matches->clear();
  return config.protocol == ClearMotProtocol::kKittiDevkit
             ? evaluateDevkit(sequence, config, matches)
             : evaluateTrackEval(sequence, config, matches);
}

ClearMotResult combineClearMot(const std::vector<ClearMotResult>& parts) {
  ClearMotResult sum;
  for (const auto& p : parts) {
    sum.tp += p.tp;
    sum.tp_ignored += p.tp_ignored;
    sum.fn += p.fn;
    sum.fn_ignored += p.fn_ignored;
    sum.fp += p.fp;
    sum.idsw += p.idsw;
    sum.frag += p.frag;
    sum.mt += p.mt;
    sum.pt += p.pt;
    sum.ml += p.ml;
    sum.num_gt += p.num_gt;
    sum.num_frames += p.num_frames;
    sum.similarity_sum += p.similarity_sum;
  }
  sum.finalize();
  return sum;
}

}  // namespace slammot::eval
