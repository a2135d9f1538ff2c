#include "eval/metrics/hota.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "eval/metrics/hungarian.hpp"

namespace slammot::eval {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Contiguous indices for the ids of a sequence.
struct IdIndex {
  std::unordered_map<int, int> gt, tr;
  explicit IdIndex(const MotSequence& seq) {
    for (const auto& f : seq.frames) {
      for (const auto& g : f.gt) gt.emplace(g.id, static_cast<int>(gt.size()));
      for (const auto& t : f.tracks) tr.emplace(t.id, static_cast<int>(tr.size()));
    }
  }
};

double mean(const HotaArray& a) {
  double s = 0.0;
  for (double v : a) s += v;
  return s / kHotaAlphas;
}

}  // namespace

double hotaAlpha(int i) { return 0.05 + i * 0.05; }

void HotaResult::finalize() {
  for (int a = 0; a < kHotaAlphas; ++a) {
    detre[a] = tp[a] / std::max(1.0, tp[a] + fn[a]);
    detpr[a] = tp[a] / std::max(1.0, tp[a] + fp[a]);
    deta[a] = tp[a] / std::max(1.0, tp[a] + fn[a] + fp[a]);
    hota[a] = std::sqrt(deta[a] * assa[a]);
  }
  hota_mean = mean(hota);
  deta_mean = mean(deta);
  assa_mean = mean(assa);
  loca_mean = mean(loca);
  detre_mean = mean(detre);
  detpr_mean = mean(detpr);
  assre_mean = mean(assre);
  asspr_mean = mean(asspr);
}

HotaResult evaluateHota(const MotSequence& raw, const HotaConfig& config) {
  validateSequence(raw);
  const MotSequence seq = removeIgnored(raw, config.ignore_match_threshold);
  HotaResult res;
  long n_gt_dets = 0, n_tr_dets = 0;
  for (const auto& f : seq.frames) {
    n_gt_dets += static_cast<long>(f.gt.size());
    n_tr_dets += static_cast<long>(f.tracks.size());
  }
  if (n_tr_dets == 0 || n_gt_dets == 0) {
    res.fn.fill(static_cast<double>(n_tr_dets == 0 ? n_gt_dets : 0));
    res.fp.fill(static_cast<double>(n_tr_dets == 0 ? 0 : n_tr_dets));
    res.loca.fill(1.0);
    res.finalize();
    return res;
  }
  const IdIndex ids(seq);
  const auto n_g = static_cast<Eigen::Index>(ids.gt.size());
  const auto n_t = static_cast<Eigen::Index>(ids.tr.size());
  Eigen::MatrixXd potential = Eigen::MatrixXd::Zero(n_g, n_t);
  Eigen::VectorXd gt_count = Eigen::VectorXd::Zero(n_g);
  Eigen::RowVectorXd tr_count = Eigen::RowVectorXd::Zero(n_t);
  std::vector<std::vector<int>> gi(seq.frames.size()), ti(seq.frames.size());
  for (std::size_t f = 0; f < seq.frames.size(); ++f) {
    const MotFrame& frame = seq.frames[f];
    for (const auto& g : frame.gt) gi[f].push_back(ids.gt.at(g.id));
    for (const auto& t : frame.tracks) ti[f].push_back(ids.tr.at(t.id));
    const Eigen::MatrixXd& s = frame.similarity;
    // Similarity normalised like an IoU over the row and column sums (soft potential matches).
    const Eigen::VectorXd row_sum = s.rowwise().sum();
    const Eigen::RowVectorXd col_sum = s.colwise().sum();
    for (Eigen::Index r = 0; r < s.rows(); ++r)
      for (Eigen::Index c = 0; c < s.cols(); ++c) {
        const double denom = row_sum(r) + col_sum(c) - s(r, c);
        if (denom > kEps) potential(gi[f][r], ti[f][c]) += s(r, c) / denom;
      }
    for (int g : gi[f]) gt_count(g) += 1.0;
    for (int t : ti[f]) tr_count(t) += 1.0;
  }
  Eigen::MatrixXd alignment(n_g, n_t);
  for (Eigen::Index r = 0; r < n_g; ++r)
    for (Eigen::Index c = 0; c < n_t; ++c)
      alignment(r, c) = potential(r, c) / (gt_count(r) + tr_count(c) - potential(r, c));

  std::vector<Eigen::MatrixXd> match_count(kHotaAlphas, Eigen::MatrixXd::Zero(n_g, n_t));
  for (std::size_t f = 0; f < seq.frames.size(); ++f) {
    const MotFrame& frame = seq.frames[f];
    const auto ng = static_cast<int>(frame.gt.size());
    const auto nt = static_cast<int>(frame.tracks.size());
    if (ng == 0 || nt == 0) {
      for (int a = 0; a < kHotaAlphas; ++a) {
        res.fp[a] += nt;
        res.fn[a] += ng;
      }
      continue;
    }
    Eigen::MatrixXd score(ng, nt);
    for (int r = 0; r < ng; ++r)
      for (int c = 0; c < nt; ++c)
        score(r, c) = alignment(gi[f][r], ti[f][c]) * frame.similarity(r, c);
    const std::vector<int> col = solveAssignment(-score);
    for (int a = 0; a < kHotaAlphas; ++a) {
      const double alpha = hotaAlpha(a);
      int n_matches = 0;
      for (int r = 0; r < ng; ++r) {
        if (col[r] < 0) continue;
        const double s = frame.similarity(r, col[r]);
        if (s < alpha - kEps) continue;
        ++n_matches;
        res.loca[a] += s;
        match_count[a](gi[f][r], ti[f][col[r]]) += 1.0;
      }
      res.tp[a] += n_matches;
      res.fn[a] += ng - n_matches;
      res.fp[a] += nt - n_matches;
    }
  }
  for (int a = 0; a < kHotaAlphas; ++a) {
    const Eigen::MatrixXd& m = match_count[a];
    double assa = 0.0, assre = 0.0, asspr = 0.0;
    for (Eigen::Index r = 0; r < n_g; ++r)
      for (Eigen::Index c = 0; c < n_t; ++c) {
        const double k = m(r, c);
        if (k == 0.0) continue;
        assa += k * k / std::max(1.0, gt_count(r) + tr_count(c) - k);
        assre += k * k / std::max(1.0, gt_count(r));
        asspr += k * k / std::max(1.0, tr_count(c));
      }
    const double tp = std::max(1.0, res.tp[a]);
    res.assa[a] = assa / tp;
    res.assre[a] = assre / tp;
    res.asspr[a] = asspr / tp;
    res.loca[a] = std::max(1e-10, res.loca[a]) / std::max(1e-10, res.tp[a]);
  }
  res.finalize();
  return res;
}

HotaResult combineHota(const std::vector<HotaResult>& parts) {
  HotaResult out;
  for (const auto& p : parts)
    for (int a = 0; a < kHotaAlphas; ++a) {
      out.tp[a] += p.tp[a];
      out.fn[a] += p.fn[a];
      out.fp[a] += p.fp[a];
      out.assa[a] += p.assa[a] * p.tp[a];
      out.assre[a] += p.assre[a] * p.tp[a];
      out.asspr[a] += p.asspr[a] * p.tp[a];
      out.loca[a] += p.loca[a] * p.tp[a];
    }
  for (int a = 0; a < kHotaAlphas; ++a) {
    out.assa[a] /= std::max(1.0, out.tp[a]);
    out.assre[a] /= std::max(1.0, out.tp[a]);
    out.asspr[a] /= std::max(1.0, out.tp[a]);
    out.loca[a] = std::max(1e-10, out.loca[a]) / std::max(1e-10, out.tp[a]);
  }
  out.finalize();
  return out;
}

void IdentityResult::finalize() {
  const double tp = static_cast<double>(idtp);
  idr = tp / std::max(1.0, tp + static_cast<double>(idfn));
  idp = tp / std::max(1.0, tp + static_cast<double>(idfp));
  idf1 = tp / std::max(1.0, tp + 0.5 * static_cast<double>(idfp + idfn));
}

IdentityResult evaluateIdentity(const MotSequence& raw, const IdentityConfig& config) {
  validateSequence(raw);
  const MotSequence seq = removeIgnored(raw, config.ignore_match_threshold);
  const IdIndex ids(seq);
  const auto n_g = static_cast<Eigen::Index>(ids.gt.size());
  const auto n_t = static_cast<Eigen::Index>(ids.tr.size());
  IdentityResult res;
  Eigen::MatrixXd potential = Eigen::MatrixXd::Zero(n_g, n_t);
  long n_gt_dets = 0, n_tr_dets = 0;
  for (const auto& frame : seq.frames) {
    n_gt_dets += static_cast<long>(frame.gt.size());
    n_tr_dets += static_cast<long>(frame.tracks.size());
    for (std::size_t r = 0; r < frame.gt.size(); ++r)
      for (std::size_t c = 0; c < frame.tracks.size(); ++c)
        if (frame.similarity(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) >=
            config.threshold - kEps)
          potential(ids.gt.at(frame.gt[r].id), ids.tr.at(frame.tracks[c].id)) += 1.0;
  }
  // IDTP = the best one-to-one assignment of GT ids to track ids by co-matched frames.
  long idtp = 0;
  if (n_g > 0 && n_t > 0) {
    const std::vector<int> col = solveAssignment(-potential);
    for (Eigen::Index r = 0; r < n_g; ++r)
      if (col[r] >= 0) idtp += static_cast<long>(potential(r, col[r]));
  }
  res.idtp = idtp;
  res.idfn = n_gt_dets - idtp;
  res.idfp = n_tr_dets - idtp;
  res.finalize();
  return res;
}

IdentityResult combineIdentity(const std::vector<IdentityResult>& parts) {
  IdentityResult out;
  for (const auto& p : parts) {
    out.idtp += p.idtp;
    out.idfn += p.idfn;
    out.idfp += p.idfp;
  }
  out.finalize();
  return out;
}

}  // namespace slammot::eval
