#include "eval/metrics/metrics_json.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace slammot::eval {
namespace {

nlohmann::json array(const HotaArray& a) {
  return nlohmann::json(std::vector<double>(a.begin(), a.end()));
}

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, out);
    else if (!it->is_array())
      out.emplace_back(key, *it);
  }
}

std::string csvCell(const nlohmann::json& v) {
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  if (v.is_number_float()) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.10g", v.get<double>());
    return buf;
  }
  if (v.is_null()) return "";
  return v.dump();
}

}  // namespace

nlohmann::json toJson(const ClearMotResult& r) {
  return {{"mota", r.mota},
          {"motp", r.motp},
          {"moda", r.moda},
          {"idsw", r.idsw},
          {"frag", r.frag},
          {"recall", r.recall},
          {"precision", r.precision},
          {"f1", r.f1},
          {"mt", r.mt},
          {"pt", r.pt},
          {"ml", r.ml},
          {"mt_ratio", r.mt_ratio},
          {"pt_ratio", r.pt_ratio},
          {"ml_ratio", r.ml_ratio},
          {"tp", r.tp},
          {"fp", r.fp},
          {"fn", r.fn},
          {"tp_ignored", r.tp_ignored},
          {"fn_ignored", r.fn_ignored},
          {"num_gt", r.num_gt},
          {"num_frames", r.num_frames}};
}

nlohmann::json toJson(const HotaResult& r, bool per_alpha) {
  nlohmann::json j = {{"hota", r.hota_mean},   {"deta", r.deta_mean},   {"assa", r.assa_mean},
                      {"loca", r.loca_mean},   {"detre", r.detre_mean}, {"detpr", r.detpr_mean},
                      {"assre", r.assre_mean}, {"asspr", r.asspr_mean}};
  if (per_alpha) {
    std::vector<double> alphas;
    for (int a = 0; a < kHotaAlphas; ++a) alphas.push_back(hotaAlpha(a));
    j["alpha"] = alphas;
    j["hota_per_alpha"] = array(r.hota);
    j["deta_per_alpha"] = array(r.deta);
    j["assa_per_alpha"] = array(r.assa);
    j["loca_per_alpha"] = array(r.loca);
  }
  return j;
}

nlohmann::json toJson(const IdentityResult& r) {
  return {{"idf1", r.idf1}, {"idr", r.idr},   {"idp", r.idp},
          {"idtp", r.idtp}, {"idfn", r.idfn}, {"idfp", r.idfp}};
}

nlohmann::json toJson(const RecallSweepResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : r.points)
    points.push_back({{"score_threshold", p.score_threshold},
                      {"recall", p.recall},
                      {"smota", p.smota},
                      {"mota", p.mota},
                      {"motp", p.motp}});
  return {{"samota", r.samota},       {"amota", r.amota},
          {"amotp", r.amotp},         {"best_threshold", r.best_threshold},
          {"best_mota", r.best.mota}, {"best", toJson(r.best)},
          {"points", points}};
}

nlohmann::json toJson(const TrajectoryErrorResult& r) {
  return {{"ate_rmse", r.ate.rmse_m},
          {"ate_mean", r.ate.mean_m},
          {"ate_max", r.ate.max_m},
          {"ate_aligned_rmse", r.ate_aligned.rmse_m},
          {"ate_aligned_mean", r.ate_aligned.mean_m},
          {"ate_aligned_max", r.ate_aligned.max_m},
          {"rpe_trans_rmse_m", r.rpe_trans_rmse_m},
          {"rpe_rot_rmse_deg", r.rpe_rot_rmse_deg},
          {"rpe_trans_mean_m", r.rpe_trans_mean_m},
          {"rpe_rot_mean_deg", r.rpe_rot_mean_deg},
          {"rpe_trans_pct", r.kitti_trans_pct},
          {"rpe_rot_deg_per_100m", r.kitti_rot_deg_per_100m},
          {"rpe_segments", r.num_segments}};
}

nlohmann::json idRecoveryRates(const IdRecoveryResult& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, c] : r.by_gap) j[std::to_string(k)] = c.rate();
  return j;
}

nlohmann::json toJson(const IdRecoveryResult& r) {
  nlohmann::json gaps = nlohmann::json::object(), rec = nlohmann::json::object();
  for (const auto& [k, c] : r.by_gap) {
    gaps[std::to_string(k)] = c.gaps;
    rec[std::to_string(k)] = c.recovered;
  }
  return {{"rates", idRecoveryRates(r)},
          {"gaps", gaps},
          {"recovered", rec},
          {"total_rate", r.total.rate()},
          {"total_gaps", r.total.gaps}};
}

nlohmann::json toJson(const ObjectErrorSummary& r) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : r.objects)
    objects.push_back({{"gt_id", o.gt_id},
                       {"track_id", o.track_id},
                       {"gt_frames", o.gt_frames},
                       {"tracked_frames", o.tracked_frames},
                       {"longitudinal_rmse_m", o.longitudinal_rmse_m},
                       {"lateral_rmse_m", o.lateral_rmse_m},
                       {"yaw_rmse_rad", o.yaw_rmse_rad}});
  return {{"longitudinal_rmse_m", r.longitudinal_rmse_m},
          {"lateral_rmse_m", r.lateral_rmse_m},
          {"yaw_rmse_rad", r.yaw_rmse_rad},
          {"mean_tracked_frames", r.mean_tracked_frames},
          {"objects", objects}};
}

std::string jsonRowsToCsv(const std::vector<nlohmann::json>& rows) {
  // Identifying columns first, the metrics after them (JSON objects iterate alphabetically).
  std::vector<std::string> header;
  for (const char* key : {"sequence", "class", "method"})
    if (std::any_of(rows.begin(), rows.end(),
                    [&](const nlohmann::json& r) { return r.contains(key); }))
      header.emplace_back(key);
  std::vector<std::map<std::string, nlohmann::json>> flat;
  for (const auto& row : rows) {
    std::vector<std::pair<std::string, nlohmann::json>> cells;
    flatten(row, "", cells);
    std::map<std::string, nlohmann::json> m;
    for (auto& [k, v] : cells) {
      if (std::find(header.begin(), header.end(), k) == header.end()) header.push_back(k);
      m[k] = v;
    }
    flat.push_back(std::move(m));
  }
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += "\n";
  for (const auto& m : flat) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (i) out += ",";
      const auto it = m.find(header[i]);
      if (it != m.end()) out += csvCell(it->second);
    }
    out += "\n";
  }
  return out;
}

}  // namespace slammot::eval
