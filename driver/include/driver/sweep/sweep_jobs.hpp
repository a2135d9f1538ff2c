#pragma once
// A study's jobs: one independent `slammot run` process per (seed x axis values), each writing
// into DIR/job-NNNN/ (its results.json plus a job.json naming its parameters).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/sweep/study.hpp"

namespace slammot::driver {

struct SweepJob {
  std::string id;  ///< "job-0001", ...
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> params;  ///< Axis name -> value, axis order.
  std::filesystem::path out_dir;
  std::vector<std::string> args;  ///< After the binary: run ... --out.
};

/// Cross product of seeds and axis values, seeds innermost (so a partial job list still covers
/// every axis value early); job ids numbered from 1.
std::vector<SweepJob> expandJobs(const Study& study, const std::filesystem::path& sweep_dir);

/// POSIX shell quoting ('...' with embedded quotes escaped) when a word needs it.
std::string shellQuote(const std::string& word);
/// One line for GNU parallel / a Slurm array: binary and args, shell-quoted.
std::string jobCommandLine(const std::string& binary, const SweepJob& job);

/// job.json: {"id", "seed", "params": {axis: value}, "command": [...]}.
nlohmann::json jobJson(const SweepJob& job, const std::string& binary);
/// study.json: the resolved study, so `--merge` knows the axes and the curve axis.
nlohmann::json studyJson(const Study& study);

}  // namespace slammot::driver
