#include "driver/sweep/sweep_jobs.hpp"

#include <cstdio>

#include "driver/version.hpp"

namespace slammot::driver {

std::vector<SweepJob> expandJobs(const Study& study, const std::filesystem::path& sweep_dir) {
  // Odometer over the axes (last axis fastest), seeds innermost.
  std::vector<std::size_t> idx(study.axes.size(), 0);
  std::vector<SweepJob> jobs;
  while (true) {
    for (const auto seed : study.seeds) {
      SweepJob job;
      char id[32];
      std::snprintf(id, sizeof(id), "job-%04zu", jobs.size() + 1);
      job.id = id;
      job.seed = seed;
      job.out_dir = sweep_dir / job.id;
      job.args = {"run",     study.scenario,       "--method", study.methods,
                  "--seed",  std::to_string(seed), "--out",    job.out_dir.string(),
                  "--quiet", "--no-report",        "--force"};  // the sweep owns its job folders
      if (study.frames > 0) {
        job.args.push_back("--frames");
        job.args.push_back(std::to_string(study.frames));
      }
      for (const auto& f : study.fixed) {
        job.args.push_back("--set");
        job.args.push_back(f);
      }
      job.args.insert(job.args.end(), study.fixed_flags.begin(), study.fixed_flags.end());
      for (std::size_t a = 0; a < study.axes.size(); ++a) {
        const auto& axis = study.axes[a];
        job.params.emplace_back(axis.name, axis.values[idx[a]]);
        if (axis.flag.empty()) {
          job.args.push_back("--set");
          job.args.push_back(axis.set_key + "=" + axis.values[idx[a]]);
        } else {
          job.args.push_back(axis.flag);
          job.args.push_back(axis.values[idx[a]]);
        }
      }
      jobs.push_back(std::move(job));
    }
    std::size_t a = study.axes.size();
    while (a > 0) {
      --a;
      if (++idx[a] < study.axes[a].values.size()) break;
      idx[a] = 0;
      if (a == 0) return jobs;
    }
    if (study.axes.empty()) return jobs;
  }
}

std::string shellQuote(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./=:,+@%") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string jobCommandLine(const std::string& binary, const SweepJob& job) {
  std::string line = shellQuote(binary);
  for (const auto& a : job.args) line += " " + shellQuote(a);
  return line;
}

nlohmann::json jobJson(const SweepJob& job, const std::string& binary) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : job.params) params[name] = value;
  nlohmann::json command = nlohmann::json::array({binary});
  for (const auto& a : job.args) command.push_back(a);
  return {{"schema_version", kJsonSchemaVersion},
          {"id", job.id},
          {"seed", job.seed},
          {"params", params},
          {"command", command}};
}

nlohmann::json studyJson(const Study& study) {
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : study.axes)
    axes.push_back({{"name", a.name}, {"set", a.set_key}, {"flag", a.flag}, {"values", a.values}});
  return {{"schema_version", kJsonSchemaVersion},
          {"name", study.name},
          {"scenario", study.scenario},
          {"methods", study.methods},
          {"frames", study.frames},
          {"seeds", study.seeds},
          {"axes", axes},
          {"fixed", study.fixed},
          {"fixed_flags", study.fixed_flags},
          {"curve_axis", study.curve_axis}};
}

}  // namespace slammot::driver
