#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "driver/run/results_json.hpp"
#include "driver/sweep/study.hpp"
#include "driver/sweep/sweep_command.hpp"
#include "driver/sweep/sweep_jobs.hpp"
#include "driver/sweep/sweep_merge.hpp"
#include "driver_test_stream.hpp"
#include "eval/run_paths.hpp"

namespace slammot::driver {
namespace {

const char* kStudy = R"(
scenario: smoke
methods: [conf, ab3dmot]
frames: 50
seeds: {from: 1, to: 2}
curve_axis: gap_length
axes:
  - {name: gap_length, flag: --gap-length, values: [0, 3, 6]}
  - {name: profile, set: detector.profile, values: [pvrcnn, pointrcnn]}
fixed: {detector.random_miss_rate: 0.0, --gap-period: 50}
)";

TEST(Study, ParsesAxesSeedsAndFixedOverrides) {
  const Study s = parseStudy(kStudy, "mem.yaml");
  EXPECT_EQ(s.scenario, "smoke");
  EXPECT_EQ(s.methods, "conf,ab3dmot");
  EXPECT_EQ(s.frames, 50);
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"0", "3", "6"}));
  EXPECT_EQ(s.fixed, (std::vector<std::string>{"detector.random_miss_rate=0.0"}));
  EXPECT_EQ(s.fixed_flags, (std::vector<std::string>{"--gap-period", "50"}));
  EXPECT_EQ(s.axes[0].flag, "--gap-length");
  EXPECT_EQ(s.curve_axis, "gap_length");
}

TEST(Study, FixedSwitchesPassOnlyWhenTrue) {
  const Study s =
      parseStudy("scenario: x\nfixed: {--gt-ego: true, --keep-dynamic-points: false}\n", "m");
  EXPECT_EQ(s.fixed_flags, (std::vector<std::string>{"--gt-ego"}));
  EXPECT_THROW(parseStudy("scenario: x\nfixed: {--gt-ego: 3}\n", "m"), std::invalid_argument);
  try {
    parseStudy("scenario: x\nframes: 10\nframes: 20\n", "m.yaml");
    ADD_FAILURE() << "duplicate key accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("m.yaml:3:1: frames: duplicate key 'frames' (first on line 2)"),
        std::string::npos)
        << e.what();
  }
}

TEST(Study, RangesExpand) {
  const Study s = parseStudy(
      "scenario: x\naxes: [{name: k, set: detector.a, values: {from: 0, to: 20}}]\n", "m");
  EXPECT_EQ(s.axes[0].values.size(), 21u);
  EXPECT_EQ(s.axes[0].values.back(), "20");
}

TEST(Study, ErrorsNameFileAndKey) {
  auto message = [](const std::string& text) {
    try {
      parseStudy(text, "study.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("scenario: x\nbogus: 1\n").find("'bogus'"), std::string::npos);
  EXPECT_NE(message("methods: all\n").find("'scenario'"), std::string::npos);
  EXPECT_NE(message("scenario: x\nmethods: [conf, nope]\n").find("nope"), std::string::npos);
  EXPECT_NE(message("scenario: x\naxes: [{name: k, set: sumo.x, values: [1]}]\n").find("sumo"),
            std::string::npos);
  EXPECT_NE(message("scenario: x\ncurve_axis: k\n").find("curve_axis"), std::string::npos);
  EXPECT_NE(message("scenario: x\naxes: [{name: k, flag: --seed, values: [1]}]\n").find("--seed"),
            std::string::npos);
  EXPECT_NE(message("scenario: x\naxes: [{name: k, values: [1]}]\n").find("exactly one"),
            std::string::npos);
  EXPECT_NE(message("scenario: x\nbogus: 1\n").find("study.yaml"), std::string::npos);
}

TEST(SweepJobs, CrossProductWithOverrides) {
  const Study s = parseStudy(kStudy, "mem.yaml");
  const auto jobs = expandJobs(s, "/tmp/sw");
  ASSERT_EQ(jobs.size(), 3u * 2u * 2u);
  EXPECT_EQ(jobs.front().id, "job-0001");
  EXPECT_EQ(jobs.back().id, "job-0012");
  EXPECT_EQ(jobs[0].seed, 1u);
  EXPECT_EQ(jobs[1].seed, 2u) << "seeds innermost";
  EXPECT_EQ(jobs[2].params[1].second, "pointrcnn") << "last axis next";
  const std::string line = jobCommandLine("/opt/slammot", jobs[5]);
  EXPECT_EQ(
      line.rfind("/opt/slammot run smoke --method conf,ab3dmot --seed 2 --out /tmp/sw/job-0006", 0),
      0u)
      << line;
  EXPECT_NE(line.find("--gap-length 3"), std::string::npos) << line;
  EXPECT_NE(line.find("--gap-period 50"), std::string::npos) << line;
  EXPECT_NE(line.find("--set detector.profile=pvrcnn"), std::string::npos) << line;
  EXPECT_NE(line.find("--set detector.random_miss_rate=0.0"), std::string::npos) << line;
  EXPECT_NE(line.find("--frames 50"), std::string::npos) << line;
  EXPECT_NE(line.find("--quiet --no-report"), std::string::npos) << line;
  const auto j = jobJson(jobs[5], "/opt/slammot");
  EXPECT_EQ(j.at("params").at("gap_length"), "3");
  EXPECT_EQ(j.at("seed"), 2);
}

TEST(SweepJobs, ShellQuoting) {
  EXPECT_EQ(shellQuote("plain-word_1.yaml"), "plain-word_1.yaml");
  EXPECT_EQ(shellQuote("a b"), "'a b'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("{x: [1, 2]}"), "'{x: [1, 2]}'");
  EXPECT_EQ(shellQuote(""), "''");
}

TEST(SweepCommand, EmitJobsWritesOneCommandPerLineAndRunsNothing) {
  const auto dir = test::freshTempDir("emit");
  eval::writeFileAtomic(dir / "study.yaml", kStudy);
  SweepOptions o;
  o.study = (dir / "study.yaml").string();
  o.emit_jobs = dir / "jobs.list";
  o.out_dir = dir / "sweep";
  o.binary = "/opt/slammot";
  std::ostringstream out, err;
  ASSERT_EQ(sweepCommand(o, out, err), 0) << err.str();
  std::ifstream in(dir / "jobs.list");
  int lines = 0;
  for (std::string l; std::getline(in, l); ++lines)
    EXPECT_EQ(l.rfind("/opt/slammot run smoke", 0), 0u);
  EXPECT_EQ(lines, 12);
  EXPECT_TRUE(std::filesystem::exists(dir / "sweep" / "study.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "sweep" / "job-0012" / "job.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "sweep" / "job-0001" / "results.json"));
}

/// A fabricated per-run results.json: IDSW and recovery at k fall with the seed, as a real sweep
/// would vary, so the merge's means are checkable by hand.
void fabricateJob(const std::filesystem::path& dir, int n, int k, std::uint64_t seed) {
  char id[16];
  std::snprintf(id, sizeof(id), "job-%04d", n);
  const auto job = dir / id;
  nlohmann::json params = {{"gap_length", std::to_string(k)}};
  eval::writeFileAtomic(job / "job.json",
                        nlohmann::json{{"id", id}, {"seed", seed}, {"params", params}}.dump());
  RunResults r{"smoke", seed, {}};
  for (const char* m : {"conf", "ab3dmot"}) {
    MethodScores s;
    s.method = m;
    s.mota = 0.8;
    s.idsw = (std::string(m) == "conf" ? 1 : 5) * k + static_cast<int>(seed);
    if (k > 0) s.id_recovery[k] = std::string(m) == "conf" ? 1.0 : 0.5 / static_cast<double>(seed);
    r.methods.push_back(s);
  }
  eval::writeFileAtomic(job / "results.json", toJson(r).dump(2));
}

TEST(SweepMerge, AggregatesFabricatedRuns) {
  const auto dir = test::freshTempDir("merge");
  int n = 1;
  for (int k : {0, 4, 8})
    for (std::uint64_t seed : {1u, 2u}) fabricateJob(dir, n++, k, seed);
  std::filesystem::create_directories(dir / "job-0099");  // a job that never finished
  const SweepMerge m = mergeSweep(dir);
  EXPECT_EQ(m.rows.size(), 6u * 2u);
  EXPECT_EQ(m.curve_axis, "gap_length");
  EXPECT_EQ(m.missing, (std::vector<std::string>{"job-0099"}));
  const std::string curve = sweepCurveCsv(m);
  EXPECT_EQ(curve.substr(0, curve.find('\n')),
            "gap_length,method,runs,idsw_mean,idsw_std,id_recovery_at_k_mean,id_recovery_mean,"
            "mota_mean,hota_mean");
  // k = 4: conf IDSW 5 and 6 (mean 5.5), ab3dmot 21 and 22 (mean 21.5); ab3dmot recovery
  // 0.5 and 0.25 (mean 0.375).
  EXPECT_NE(curve.find("\n4,conf,2,5.5,0.707107,1,1,0.8,\n"), std::string::npos) << curve;
  EXPECT_NE(curve.find("\n4,ab3dmot,2,21.5,0.707107,0.375,0.375,0.8,\n"), std::string::npos)
      << curve;
  EXPECT_NE(curve.find("\n0,conf,2,1.5,"), std::string::npos) << "k sorted numerically";
  EXPECT_LT(curve.find("\n4,conf"), curve.find("\n8,conf"));
  const std::string runs = sweepRunsCsv(m);
  EXPECT_EQ(runs.substr(0, runs.find('\n')),
            "job,seed,gap_length,method,mota,hota,idsw,frag,id_recovery,id_recovery_at_k,"
            "ate_rmse,core_ms");
  const std::string table = formatSweepTable(m);
  EXPECT_NE(table.find("job-0099"), std::string::npos);
}

/// A sweep folder of two finished jobs, one that failed (log.txt only), one whose run was cut
/// (status "running") and one that jobs.txt lists but has no folder.
std::filesystem::path partialSweep(const std::string& name) {
  const auto dir = test::freshTempDir(name);
  fabricateJob(dir, 1, 0, 1);
  fabricateJob(dir, 2, 4, 1);
  eval::writeFileAtomic(dir / "job-0003" / "log.txt", "slammot run: error: boom\n");
  fabricateJob(dir, 4, 8, 1);
  auto cut = nlohmann::json::parse(std::ifstream(dir / "job-0004" / "results.json"));
  cut["status"] = "running";
  eval::writeFileAtomic(dir / "job-0004" / "results.json", cut.dump());
  std::string jobs;
  for (int n = 1; n <= 5; ++n)
    jobs += "/opt/slammot run smoke --seed 1 --out '" + dir.string() + "/job-000" +
            std::to_string(n) + "' --quiet --no-report\n";
  eval::writeFileAtomic(dir / "jobs.txt", jobs);
  return dir;
}

TEST(SweepMerge, NamesFailedCutAndAbsentJobs) {
  const SweepMerge m = mergeSweep(partialSweep("merge_partial_list"));
  EXPECT_EQ(m.missing, (std::vector<std::string>{"job-0003", "job-0004", "job-0005"}));
  ASSERT_EQ(m.missing_why.size(), 3u);
  EXPECT_NE(m.missing_why[0].find("log.txt"), std::string::npos) << m.missing_why[0];
  EXPECT_NE(m.missing_why[1].find("running"), std::string::npos) << m.missing_why[1];
  EXPECT_NE(m.missing_why[2].find("jobs.txt"), std::string::npos) << m.missing_why[2];
  EXPECT_EQ(m.rows.size(), 2u * 2u) << "the cut job's figures stay out of the tables";
}

TEST(SweepCommand, PartialMergeExitsOneUnlessAllowed) {
  const auto dir = partialSweep("merge_partial");
  SweepOptions o;
  o.merge_dir = dir;
  o.report = false;
  std::ostringstream out, err;
  EXPECT_EQ(sweepCommand(o, out, err), 1) << err.str();
  EXPECT_NE(err.str().find("3 job(s) missing or failed"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("job-0003"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("--allow-partial"), std::string::npos) << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "sweep_curve.csv")) << "what merged is written";

  o.allow_partial = true;
  std::ostringstream out2, err2;
  EXPECT_EQ(sweepCommand(o, out2, err2), 0) << err2.str();
  EXPECT_NE(err2.str().find("warning"), std::string::npos) << err2.str();
  EXPECT_NE(err2.str().find("job-0005"), std::string::npos) << err2.str();
}

TEST(SweepCommand, CompleteMergeExitsZero) {
  const auto dir = test::freshTempDir("merge_complete");
  fabricateJob(dir, 1, 0, 1);
  fabricateJob(dir, 2, 4, 1);
  SweepOptions o;
  o.merge_dir = dir;
  o.report = false;
  std::ostringstream out, err;
  EXPECT_EQ(sweepCommand(o, out, err), 0) << err.str();
  EXPECT_EQ(err.str(), "");
}

TEST(SweepMerge, EmptyFolderIsAnError) {
  const auto dir = test::freshTempDir("merge_empty");
  EXPECT_THROW(mergeSweep(dir), std::runtime_error);
  EXPECT_THROW(mergeSweep(dir / "absent"), std::runtime_error);
}

}  // namespace
}  // namespace slammot::driver
