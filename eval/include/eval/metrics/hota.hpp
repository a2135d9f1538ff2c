#pragma once
// HOTA (Luiten et al., IJCV 2021) as TrackEval computes it: per alpha in 0.05, 0.10, ..., 0.95 a
// per-frame Hungarian on (global ID alignment x similarity), then DetA, AssA, LocA; reported
// values are the means over alpha. Also Identity (IDF1, Ristani et al. 2016).

#include <array>
#include <vector>

#include "eval/metrics/mot_sequence.hpp"

namespace slammot::eval {

constexpr int kHotaAlphas = 19;
using HotaArray = std::array<double, kHotaAlphas>;

/// alpha_i = 0.05 + 0.05 i (as numpy.arange(0.05, 0.99, 0.05) yields them).
double hotaAlpha(int i);

struct HotaConfig {
  double ignore_match_threshold = 0.5;  ///< Matching that drops ignored objects first.
};

struct HotaResult {
  // Per alpha; tp/fn/fp and the TP-weighted sums combine over sequences.
  HotaArray tp{}, fn{}, fp{};
  HotaArray assa{}, assre{}, asspr{}, loca{};
  HotaArray hota{}, deta{}, detre{}, detpr{};
  // Means over alpha, filled by finalize().
  double hota_mean = 0.0, deta_mean = 0.0, assa_mean = 0.0, loca_mean = 0.0;
  double detre_mean = 0.0, detpr_mean = 0.0, assre_mean = 0.0, asspr_mean = 0.0;

  void finalize();  ///< Det* and HOTA from tp/fn/fp and AssA, then the means.
};

HotaResult evaluateHota(const MotSequence& sequence, const HotaConfig& config = {});
/// Sums TP/FN/FP, TP-weights AssA/AssRe/AssPr/LocA, as TrackEval's combine_sequences.
HotaResult combineHota(const std::vector<HotaResult>& parts);

struct IdentityConfig {
  double threshold = 0.5;  ///< Similarity at which a pair counts as an ID match.
  double ignore_match_threshold = 0.5;
};

struct IdentityResult {
  long idtp = 0, idfn = 0, idfp = 0;
  double idf1 = 0.0, idr = 0.0, idp = 0.0;
  void finalize();
};

IdentityResult evaluateIdentity(const MotSequence& sequence, const IdentityConfig& config = {});
IdentityResult combineIdentity(const std::vector<IdentityResult>& parts);

}  // namespace slammot::eval
