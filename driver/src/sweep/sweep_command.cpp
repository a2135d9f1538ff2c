#include "driver/sweep/sweep_command.hpp"

#include <unistd.h>

#include <ctime>
#include <ostream>
#include <stdexcept>

#include "driver/report/report.hpp"
#include "driver/run/progress_bar.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/sweep/process_pool.hpp"
#include "driver/sweep/study.hpp"
#include "driver/sweep/sweep_jobs.hpp"
#include "driver/sweep/sweep_merge.hpp"
#include "eval/run_paths.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

std::string selfExecutable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot find the slammot executable (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

/// Names every missing job on `err`; a partial merge is an error (1) unless allowed, so a CI step
/// or script never takes curves with holes for complete ones.
int partialVerdict(const MergeOutcome& merged, bool allow_partial, std::ostream& err) {
  if (merged.missing.empty()) return 0;
  const char* kind = allow_partial ? "warning" : "error";
  err << "slammot sweep: " << kind << ": " << merged.missing.size()
      << " job(s) missing or failed:\n";
  for (const auto& line : merged.missing) err << "  " << line << "\n";
  if (allow_partial) {
    err << "slammot sweep: warning: merged the other jobs anyway (--allow-partial)\n";
    return 0;
  }
  err << "slammot sweep: error: the tables hold the other jobs only; rerun the missing ones, or "
         "pass --allow-partial to accept a partial merge\n";
  return 1;
}

}  // namespace

MergeOutcome mergeAndWrite(const fs::path& dir, bool report, std::ostream& err) {
  const SweepMerge merge = mergeSweep(dir);
  eval::writeFileAtomic(dir / "sweep_runs.csv", sweepRunsCsv(merge));
  eval::writeFileAtomic(dir / "sweep_curve.csv", sweepCurveCsv(merge));
  MergeOutcome outcome{formatSweepTable(merge), merge.missing_why};
  if (report) {
    const ReportOutcome r = writeSweepReport(dir, outcome.table);
    if (!r.warning.empty()) err << "slammot sweep: warning: " << r.warning << "\n";
  }
  return outcome;
}

namespace {

/// `--merge DIR`: merge the finished jobs of a sweep folder.
int mergeCommand(const SweepOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const FolderStatus status = runFolderStatus(o.merge_dir);
    if (!status.complete() && !o.allow_partial) requireCompleteFolder(o.merge_dir, "--merge");
    if (!status.complete())
      err << "slammot sweep: warning: " << status.folder.string() << ": "
          << incompleteReason(status) << "; merging it anyway (--allow-partial)\n";
    const MergeOutcome merged = mergeAndWrite(o.merge_dir, o.report, err);
    out << merged.table << "merged into " << (o.merge_dir / "sweep_curve.csv").string() << "\n";
    return partialVerdict(merged, o.allow_partial, err);
  } catch (const std::exception& e) {
    err << "slammot sweep: error: " << e.what() << "\n";
    return 1;
  }
}

/// study.json, each job's job.json and jobs.txt (one command line a job); returns jobs.txt.
std::string writeJobFiles(const Study& study, const std::vector<SweepJob>& jobs,
                          const fs::path& dir, const std::string& binary) {
  eval::writeFileAtomic(dir / "study.json", studyJson(study).dump(2) + "\n");
  std::string lines;
  for (const auto& job : jobs) {
    eval::writeFileAtomic(job.out_dir / "job.json", jobJson(job, binary).dump(2) + "\n");
    lines += jobCommandLine(binary, job) + "\n";
  }
  eval::writeFileAtomic(dir / "jobs.txt", lines);
  return lines;
}

/// Runs the jobs `o.jobs` at a time, naming each failed one; returns how many failed.
int runJobs(const SweepOptions& o, const Study& study, const std::vector<SweepJob>& jobs,
            const std::string& binary, std::ostream& err) {
  std::vector<ProcessSpec> specs;
  for (const auto& job : jobs) {
    std::vector<std::string> argv{binary};
    argv.insert(argv.end(), job.args.begin(), job.args.end());
    specs.push_back({argv, job.out_dir / "log.txt"});
  }
  ProgressBar bar("sweep " + study.name, "jobs", !o.quiet);
  int failed_count = 0;
  const std::vector<int> status =
      runProcessPool(specs, o.jobs, [&](int done, int total, int failed) {
        failed_count = failed;
        bar.update(done, total);
      });
  bar.finish();
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (status[i] != 0)
      err << "slammot sweep: " << jobs[i].id << " failed (exit " << status[i] << "), see "
          << (jobs[i].out_dir / "log.txt").string() << "\n";
  return failed_count;
}

}  // namespace

int sweepCommand(const SweepOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.merge_dir.empty()) return mergeCommand(o, out, err);
  Study study;
  try {
    if (o.study.empty()) throw std::invalid_argument("give a STUDY.yaml or --merge DIR");
    if (o.jobs < 1) throw std::invalid_argument("--jobs must be at least 1");
    study = loadStudy(o.study);
  } catch (const std::exception& e) {
    err << "slammot sweep: error: " << e.what() << "\n";
    return 2;
  }
  const fs::path dir =
      o.out_dir.empty()
          ? eval::defaultRunDir(fs::current_path(), "sweep-" + study.name, std::time(nullptr))
          : o.out_dir;
  try {
    RunFolder folder(dir, false, "sweep", FolderClaim::kAsIs);
    const std::string binary = o.binary.empty() ? selfExecutable() : o.binary;
    const std::vector<SweepJob> jobs = expandJobs(study, dir);
    const std::string lines = writeJobFiles(study, jobs, dir, binary);
    if (!o.emit_jobs.empty()) {
      eval::writeFileAtomic(o.emit_jobs, lines);
      out << jobs.size() << " jobs written to " << o.emit_jobs.string()
          << " (one command per line), e.g.\n  parallel -j " << o.jobs << " < "
          << o.emit_jobs.string() << "\nthen merge with\n  " << binary << " sweep --merge "
          << dir.string() << "\n";
      folder.complete();
      return 0;
    }
    const int failed_count = runJobs(o, study, jobs, binary, err);
    const MergeOutcome merged = mergeAndWrite(dir, o.report, err);
    out << merged.table << "sweep folder: " << dir.string() << " ("
        << jobs.size() - static_cast<std::size_t>(failed_count) << "/" << jobs.size()
        << " jobs ok)\n";
    const int verdict = partialVerdict(merged, o.allow_partial, err);
    throwIfStopped();
    folder.complete();
    return failed_count != 0 && !o.allow_partial ? 1 : verdict;
  } catch (const std::exception& e) {
    err << "slammot sweep: error: " << e.what() << "\n";
    return failureExitCode(1);
  }
}

}  // namespace slammot::driver
