#include "driver/run/results_json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "driver/version.hpp"

namespace slammot::driver {
namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

double readNumber(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw std::runtime_error(where + ": missing key '" + key + "'");
  const json& v = j.at(key);
  if (v.is_null()) return MethodScores::kNaN;
  if (!v.is_number()) throw std::runtime_error(where + ": key '" + key + "' is not a number");
  return v.get<double>();
}

int readInt(const json& j, const char* key, const std::string& where) {
  const double v = readNumber(j, key, where);
  if (!std::isfinite(v)) throw std::runtime_error(where + ": key '" + key + "' is null");
  return static_cast<int>(std::lround(v));
}

/// The figures of a method entry or of one of its class entries (same keys, `method` aside).
MethodScores scoresFromJson(const json& m, const std::string& at) {
  MethodScores s;
  s.mota = readNumber(m, "mota", at);
  s.motp = readNumber(m, "motp", at);
  s.hota = readNumber(m, "hota", at);
  s.deta = readNumber(m, "deta", at);
  s.assa = readNumber(m, "assa", at);
  s.idsw = readInt(m, "idsw", at);
  s.frag = readInt(m, "frag", at);
  if (m.contains("clear_counts")) {  // absent in results.json written before them
    const json& c = m.at("clear_counts");
    const std::string cat = at + ".clear_counts";
    s.num_gt = readInt(c, "num_gt", cat);
    s.tp = readInt(c, "tp", cat);
    s.fp = readInt(c, "fp", cat);
    s.fn = readInt(c, "fn", cat);
  }
  s.recall = readNumber(m, "recall", at);
  s.precision = readNumber(m, "precision", at);
  s.ate_rmse = readNumber(m, "ate_rmse", at);
  s.ate_mean = readNumber(m, "ate_mean", at);
  if (m.contains("ego_nees_mean")) {  // absent in results.json written before the NEES
    s.ego_nees_mean = readNumber(m, "ego_nees_mean", at);
    s.ego_nees_samples = readInt(m, "ego_nees_samples", at);
    s.ego_nees_band_low = readNumber(m, "ego_nees_band_low", at);
    s.ego_nees_band_high = readNumber(m, "ego_nees_band_high", at);
  }
  if (!m.contains("id_recovery") || !m.at("id_recovery").is_object())
    throw std::runtime_error(at + ": missing key 'id_recovery'");
  for (const auto& [k, v] : m.at("id_recovery").items())
    s.id_recovery[std::stoi(k)] = v.is_null() ? MethodScores::kNaN : v.get<double>();
  if (!m.contains("timing_ms") || !m.at("timing_ms").is_object())
    throw std::runtime_error(at + ": missing key 'timing_ms'");
  const json& t = m.at("timing_ms");
  const std::string tat = at + ".timing_ms";
  s.timing = {readNumber(t, "odometry_ms", tat), readNumber(t, "association_ms", tat),
              readNumber(t, "solve_ms", tat), readNumber(t, "core_ms", tat),
              readNumber(t, "sim_ms", tat)};
  // Optional: results written before per-class scoring have none.
  if (m.contains("classes")) {
    if (!m.at("classes").is_object()) throw std::runtime_error(at + ": 'classes' is not a map");
    for (const auto& [name, c] : m.at("classes").items())
      s.classes.push_back({name, scoresFromJson(c, at + ".classes." + name)});
  }
  return s;
}

}  // namespace

double MethodScores::pooledIdRecovery() const {
  double recovered = 0.0, gaps = 0.0, rate_sum = 0.0;
  int rates = 0;
  for (const auto& [k, rate] : id_recovery) {
    if (!std::isfinite(rate)) continue;
    const auto it = id_recovery_gaps.find(k);
    if (it != id_recovery_gaps.end()) {
      recovered += rate * it->second;
      gaps += it->second;
    }
    rate_sum += rate;
    ++rates;
  }
  if (gaps > 0) return recovered / gaps;
  return rates > 0 ? rate_sum / rates : kNaN;
}

json toJson(const MethodScores& s) {
  json recovery = json::object();
  for (const auto& [k, rate] : s.id_recovery) recovery[std::to_string(k)] = number(rate);
  json j{{"method", s.method},
         {"mota", number(s.mota)},
         {"motp", number(s.motp)},
         {"hota", number(s.hota)},
         {"deta", number(s.deta)},
         {"assa", number(s.assa)},
         {"idsw", s.idsw},
         {"frag", s.frag},
         {"clear_counts", {{"num_gt", s.num_gt}, {"tp", s.tp}, {"fp", s.fp}, {"fn", s.fn}}},
         {"recall", number(s.recall)},
         {"precision", number(s.precision)},
         {"id_recovery", recovery},
         {"ate_rmse", number(s.ate_rmse)},
         {"ate_mean", number(s.ate_mean)},
         {"ego_nees_mean", number(s.ego_nees_mean)},
         {"ego_nees_samples", s.ego_nees_samples},
         {"ego_nees_band_low", number(s.ego_nees_band_low)},
         {"ego_nees_band_high", number(s.ego_nees_band_high)},
         {"timing_ms",
          {{"odometry_ms", number(s.timing.odometry_ms)},
           {"association_ms", number(s.timing.association_ms)},
           {"solve_ms", number(s.timing.solve_ms)},
           {"core_ms", number(s.timing.core_ms)},
           {"sim_ms", number(s.timing.sim_ms)}}}};
  if (!s.classes.empty()) {
    json classes = json::object();
    for (const ClassScores& c : s.classes) {
      json e = toJson(c.scores);
      e.erase("method");
      classes[c.name] = std::move(e);
    }
    j["classes"] = std::move(classes);
  }
  return j;
}

json toJson(const RunResults& r) {
  json methods = json::array();
  for (const auto& m : r.methods) methods.push_back(toJson(m));
  return json{{"schema_version", kJsonSchemaVersion},
              {"scenario", r.scenario},
              {"seed", r.seed},
              {"methods", methods}};
}

RunResults runResultsFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + ": not a JSON object");
  for (const char* key : {"scenario", "seed", "methods"})
    if (!j.contains(key)) throw std::runtime_error(where + ": missing key '" + key + "'");
  RunResults r;
  r.scenario = j.at("scenario").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  if (!j.at("methods").is_array()) throw std::runtime_error(where + ": 'methods' is not a list");
  int i = 0;
  for (const auto& m : j.at("methods")) {
    const std::string at = where + ": methods[" + std::to_string(i++) + "]";
    if (!m.contains("method") || !m.at("method").is_string())
      throw std::runtime_error(at + ": missing key 'method'");
    MethodScores s = scoresFromJson(m, at);
    s.method = m.at("method").get<std::string>();
    r.methods.push_back(std::move(s));
  }
  return r;
}

RunResults readRunResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  json j;
  try {
    in >> j;
  } catch (const json::parse_error& e) {
    throw std::runtime_error(path + ": invalid JSON: " + e.what());
  }
  return runResultsFromJson(j, path);
}

}  // namespace slammot::driver
