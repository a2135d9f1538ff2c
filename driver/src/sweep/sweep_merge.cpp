#include "driver/sweep/sweep_merge.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "driver/run/results_json.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/run_tables.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path.string() + ": invalid JSON: " + e.what());
  }
}

std::string num(double v, const char* spec = "%.6g") {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof(buf), spec, v);
  return buf;
}

/// Recovery rate at exactly the job's forced gap k (the curve axis value), NaN when absent.
double recoveryAtK(const SweepMerge& m, const SweepRow& row) {
  if (m.curve_axis.empty()) return MethodScores::kNaN;
  const auto p = row.params.find(m.curve_axis);
  if (p == row.params.end()) return MethodScores::kNaN;
  try {
    const auto it = row.scores.id_recovery.find(std::stoi(p->second));
    return it == row.scores.id_recovery.end() ? MethodScores::kNaN : it->second;
  } catch (const std::exception&) {
    return MethodScores::kNaN;
  }
}

struct Stat {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  void add(double v) {
    if (!std::isfinite(v)) return;
    sum += v;
    sum2 += v * v;
    ++n;
  }
  double mean() const { return n ? sum / n : MethodScores::kNaN; }
  double stddev() const {
    return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0;
  }
};

struct CurvePoint {
  std::vector<std::string> key;  // axis values..., method
  int runs = 0;
  Stat idsw, rec_k, rec, mota, hota;
};

/// Groups rows by (axis values, method) in first-seen order; numeric axes sort numerically.
std::vector<CurvePoint> curve(const SweepMerge& m) {
  std::vector<CurvePoint> points;
  for (const auto& row : m.rows) {
    std::vector<std::string> key;
    for (const auto& a : m.axes) key.push_back(row.params.count(a) ? row.params.at(a) : "");
    key.push_back(row.scores.method);
    auto it = std::find_if(points.begin(), points.end(),
                           [&](const CurvePoint& p) { return p.key == key; });
    if (it == points.end())
      it = points.insert(points.end(), CurvePoint{key, 0, {}, {}, {}, {}, {}});
    ++it->runs;
    it->idsw.add(row.scores.idsw);
    it->rec_k.add(recoveryAtK(m, row));
    it->rec.add(row.scores.pooledIdRecovery());
    it->mota.add(row.scores.mota);
    it->hota.add(row.scores.hota);
  }
  auto numericLess = [](const std::string& a, const std::string& b) {
    char* ea = nullptr;
    char* eb = nullptr;
    const double da = std::strtod(a.c_str(), &ea), db = std::strtod(b.c_str(), &eb);
    if (*ea == '\0' && *eb == '\0' && !a.empty() && !b.empty()) return da < db;
    return a < b;
  };
  std::stable_sort(points.begin(), points.end(), [&](const CurvePoint& x, const CurvePoint& y) {
    for (std::size_t i = 0; i < x.key.size(); ++i) {
      if (numericLess(x.key[i], y.key[i])) return true;
      if (numericLess(y.key[i], x.key[i])) return false;
    }
    return false;
  });
  return points;
}

/// Why a job folder gives no usable results, or "" when it does. A run writes results.json last,
/// so without it the job failed (its log.txt, written by `sweep`, says why) or never ran.
std::string jobProblem(const fs::path& job) {
  // Only the job folder's own marker: the sweep folder's says "running" while `sweep` merges.
  const FolderStatus s = runFolderStatus(job);
  if (s.has_marker && s.folder == fs::absolute(job) && !s.complete())
    return "incomplete: " + incompleteReason(s) + ", see " + (job / "log.txt").string();
  const fs::path results = job / "results.json";
  if (!fs::exists(results))
    return fs::exists(job / "log.txt")
               ? "failed or interrupted: no results.json, see " + (job / "log.txt").string()
               : "not run: no results.json";
  const auto j = readJson(results);
  const auto status = j.find("status");
  if (status != j.end() && status->is_string() && status->get<std::string>() != "complete")
    return "incomplete: results.json has status \"" + status->get<std::string>() + "\"";
  return "";
}

/// Job ids that DIR/jobs.txt lists: the last "job-<digits>" of each line's `--out` argument (the
/// path may be shell-quoted, so it is not split on blanks).
std::vector<std::string> listedJobs(const fs::path& dir) {
  std::vector<std::string> ids;
  std::ifstream in(dir / "jobs.txt");
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(" --out ");
    if (at == std::string::npos) continue;
    const std::string out = line.substr(at + 7, line.find(" --", at + 7) - (at + 7));
    const auto job = out.rfind("job-");
    if (job == std::string::npos) continue;
    auto end = job + 4;
    while (end < out.size() && std::isdigit(static_cast<unsigned char>(out[end]))) ++end;
    if (end > job + 4) ids.push_back(out.substr(job, end - job));
  }
  return ids;
}

}  // namespace

SweepMerge mergeSweep(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw std::runtime_error("sweep folder " + dir.string() + " not found");
  SweepMerge m;
  const fs::path study = dir / "study.json";
  if (fs::exists(study)) {
    const auto j = readJson(study);
    for (const auto& a : j.at("axes")) m.axes.push_back(a.at("name").get<std::string>());
    m.curve_axis = j.value("curve_axis", "");
  }
  std::vector<fs::path> jobs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && e.path().filename().string().rfind("job-", 0) == 0)
      jobs.push_back(e.path());
  if (jobs.empty()) throw std::runtime_error(dir.string() + ": no job-* folders to merge");
  std::sort(jobs.begin(), jobs.end());
  for (const auto& job : jobs) {
    const std::string id = job.filename().string();
    const std::string problem = jobProblem(job);
    if (!problem.empty()) {
      m.missing.push_back(id);
      m.missing_why.push_back(id + ": " + problem);
      continue;
    }
    const RunResults results = readRunResults((job / "results.json").string());
    SweepRow base;
    base.job = id;
    base.seed = results.seed;
    if (fs::exists(job / "job.json")) {
      const auto j = readJson(job / "job.json");
      for (const auto& [k, v] : j.at("params").items()) {
        base.params[k] = v.is_string() ? v.get<std::string>() : v.dump();
        if (std::find(m.axes.begin(), m.axes.end(), k) == m.axes.end()) m.axes.push_back(k);
      }
    }
    for (const auto& s : results.methods) {
      SweepRow row = base;
      row.scores = s;
      m.rows.push_back(std::move(row));
    }
  }
  for (const auto& id : listedJobs(dir))
    if (!fs::is_directory(dir / id)) {
      m.missing.push_back(id);
      m.missing_why.push_back(id + ": listed in jobs.txt, no folder");
    }
  if (m.curve_axis.empty() && std::find(m.axes.begin(), m.axes.end(), "gap_length") != m.axes.end())
    m.curve_axis = "gap_length";
  return m;
}

std::string sweepRunsCsv(const SweepMerge& m) {
  std::string out = "job,seed";
  for (const auto& a : m.axes) out += "," + csvField(a);
  out += ",method,mota,hota,idsw,frag,id_recovery,id_recovery_at_k,ate_rmse,core_ms\n";
  for (const auto& r : m.rows) {
    out += r.job + "," + std::to_string(r.seed);
    for (const auto& a : m.axes) out += "," + csvField(r.params.count(a) ? r.params.at(a) : "");
    out += "," + csvField(r.scores.method) + "," + num(r.scores.mota) + "," + num(r.scores.hota) +
           "," + std::to_string(r.scores.idsw) + "," + std::to_string(r.scores.frag) + "," +
           num(r.scores.pooledIdRecovery()) + "," + num(recoveryAtK(m, r)) + "," +
           num(r.scores.ate_rmse) + "," + num(r.scores.timing.core_ms) + "\n";
  }
  return out;
}

std::string sweepCurveCsv(const SweepMerge& m) {
  std::string out;
  for (const auto& a : m.axes) out += csvField(a) + ",";
  out +=
      "method,runs,idsw_mean,idsw_std,id_recovery_at_k_mean,id_recovery_mean,mota_mean,"
      "hota_mean\n";
  for (const auto& p : curve(m)) {
    for (const auto& k : p.key) out += csvField(k) + ",";
    out += std::to_string(p.runs) + "," + num(p.idsw.mean()) + "," + num(p.idsw.stddev()) + "," +
           num(p.rec_k.mean()) + "," + num(p.rec.mean()) + "," + num(p.mota.mean()) + "," +
           num(p.hota.mean()) + "\n";
  }
  return out;
}

std::string formatSweepTable(const SweepMerge& m) {
  std::string out;
  char buf[256];
  std::string head;
  for (const auto& a : m.axes) {
    std::snprintf(buf, sizeof(buf), "%12s ", a.substr(0, 12).c_str());
    head += buf;
  }
  std::snprintf(buf, sizeof(buf), "%-10s %4s %8s %9s %9s %8s", "method", "runs", "IDSW", "IDrec@k",
                "IDrec", "MOTA");
  head += buf;
  out += head + "\n" + std::string(head.size(), '-') + "\n";
  for (const auto& p : curve(m)) {
    std::string line;
    for (std::size_t i = 0; i + 1 < p.key.size(); ++i) {
      std::snprintf(buf, sizeof(buf), "%12s ", p.key[i].substr(0, 12).c_str());
      line += buf;
    }
    auto cell = [](double v, const char* spec) { return std::isfinite(v) ? num(v, spec) : "-"; };
    std::snprintf(buf, sizeof(buf), "%-10s %4d %8s %9s %9s %8s", p.key.back().c_str(), p.runs,
                  cell(p.idsw.mean(), "%.1f").c_str(), cell(p.rec_k.mean(), "%.3f").c_str(),
                  cell(p.rec.mean(), "%.3f").c_str(), cell(p.mota.mean(), "%.4f").c_str());
    out += line + buf + "\n";
  }
  if (!m.missing.empty()) {
    out += std::to_string(m.missing.size()) + " job(s) without results:";
    for (const auto& j : m.missing) out += " " + j;
    out += "\n";
  }
  return out;
}

}  // namespace slammot::driver
