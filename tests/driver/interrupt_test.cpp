// Stops real `slammot run` processes with SIGTERM and SIGKILL at several moments (early, mid-run,
// during the report's Python child) and checks the run folder afterwards: complete, or marked
// incomplete; after SIGTERM no .tmp file and no child process is left; `eval` and `sweep --merge`
// refuse the folder.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "driver/run/run_folder.hpp"
#include "kitti/kitti_test_util.hpp"

extern char** environ;

namespace slammot {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

pid_t startCli(const std::vector<std::string>& args, const fs::path& log) {
  fs::create_directories(log.parent_path());
  std::vector<std::string> all{SLAMMOT_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  EXPECT_EQ(rc, 0) << "cannot start " << all[0];
  return rc == 0 ? pid : -1;
}

/// Exit status as a shell reports it (128 + signal when killed).
int waitExit(pid_t pid) {
  int st = 0;
  if (pid <= 0) return -1;
  if (waitpid(pid, &st, 0) != pid) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

bool waitFor(const std::function<bool()>& ready, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> tmpFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") out.push_back(e.path());
  return out;
}

/// Processes (other than this one) whose command line mentions `text`: the report's Python child
/// gets the run folder as its argument.
std::vector<std::string> processesMentioning(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(getpid()))
      continue;
    std::string cmd = slurp(e.path() / "cmdline");
    for (char& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(text) != std::string::npos) out.push_back(pid + ": " + cmd);
  }
  return out;
}

/// Runs the CLI to the end; returns exit status, output into `out`.
int runCli(const std::vector<std::string>& args, const fs::path& log, std::string& out) {
  const int code = waitExit(startCli(args, log));
  out = slurp(log);
  return code;
}

struct Killed {
  int exit_code;
  driver::FolderStatus status;
  std::string log;
};

/// A one-method run of `scenario` into `dir`, sent `signal` once `moment` holds.
Killed killRun(const fs::path& dir, int frames, int signal, const std::function<bool()>& moment,
               const std::string& scenario = "smoke") {
  const fs::path log = dir.string() + ".log";
  const pid_t pid = startCli({"run", scenario, "--method", "conf", "--frames",
                              std::to_string(frames), "--out", dir.string(), "--quiet"},
                             log);
  // Never kill(-1) or a group: a failed start gives no pid to signal.
  if (pid <= 0) return {-1, {}, "could not start slammot"};
  EXPECT_TRUE(waitFor(moment, 120s)) << "the moment to stop " << dir << " never came";
  kill(pid, signal);
  const int code = waitExit(pid);
  return {code, driver::runFolderStatus(dir), slurp(log)};
}

/// What every stopped run must satisfy, and the refusals of `eval` and `sweep --merge`.
void expectRefused(const fs::path& dir, const fs::path& scratch) {
  std::string out;
  EXPECT_EQ(
      runCli({"eval", "--gt", dir.string(), "--results", dir.string()}, scratch / "e.log", out), 1);
  EXPECT_NE(out.find("is in an incomplete run folder"), std::string::npos) << out;
  EXPECT_EQ(runCli({"sweep", "--merge", dir.parent_path().string(), "--no-report"},
                   scratch / "s.log", out),
            1);
  EXPECT_NE(out.find("incomplete: the slammot run"), std::string::npos) << out;
}

TEST(Interrupt, SigtermMidRunMarksTheFolderAndLeavesNoTmp) {
  test::TempDir tmp("interrupt");
  const fs::path dir = tmp.path() / "sweep" / "job-0001";  // a sweep job, for `sweep --merge`
  // smoke holds 100 frames and ends within about 4 s, so a signal 3 s in could land after
  // results.json: 300 frames of intersection-occlusion take several times longer.
  const Killed k = killRun(
      dir, 300, SIGTERM,
      [&] {
        return fs::exists(dir / driver::kRunFolderMarker) &&
               (std::this_thread::sleep_for(2s), true);
      },
      "intersection-occlusion");
  EXPECT_EQ(k.exit_code, 143) << k.log;
  EXPECT_FALSE(fs::exists(dir / "results.json")) << "stopped too late to be mid-run";
  EXPECT_EQ(k.status.status, "interrupted") << k.log;
  EXPECT_EQ(k.status.signal, "SIGTERM");
  EXPECT_NE(k.log.find("stopped by SIGTERM"), std::string::npos) << k.log;
  EXPECT_TRUE(tmpFiles(dir).empty());
  expectRefused(dir, tmp.path());
}

TEST(Interrupt, SigtermDuringTheReportEndsThePythonChild) {
  test::TempDir tmp("interrupt");
  const fs::path dir = tmp.path() / "sweep" / "job-0001";
  const Killed k = killRun(dir, 30, SIGTERM, [&] { return fs::exists(dir / "report.log"); });
  EXPECT_EQ(k.exit_code, 143) << k.log;
  EXPECT_TRUE(fs::exists(dir / "results.json"));  // written before the report: not proof of a run
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_EQ(k.status.status, "interrupted") << k.log;
  EXPECT_TRUE(tmpFiles(dir).empty());
  EXPECT_TRUE(waitFor([&] { return processesMentioning(dir.string()).empty(); }, 5s))
      << processesMentioning(dir.string()).front();
  expectRefused(dir, tmp.path());
}

TEST(Interrupt, SigkillAtAnyMomentLeavesRunningOrNothing) {
  test::TempDir tmp("interrupt");
  const fs::path early = tmp.path() / "early" / "job-0001";
  const Killed a =
      killRun(early, 300, SIGKILL, [] { return std::this_thread::sleep_for(50ms), true; });
  EXPECT_EQ(a.exit_code, 128 + SIGKILL);
  EXPECT_TRUE(!fs::exists(early) || a.status.status == "running") << a.status.status;

  const fs::path mid = tmp.path() / "mid" / "job-0001";
  const Killed b = killRun(mid, 300, SIGKILL, [&] {
    return fs::exists(mid / driver::kRunFolderMarker) && (std::this_thread::sleep_for(2s), true);
  });
  EXPECT_EQ(b.status.status, "running");
  expectRefused(mid, tmp.path());

  // Killed during the report: the Python child gets SIGTERM from the kernel (parent-death signal).
  const fs::path rep = tmp.path() / "report" / "job-0001";
  const Killed c = killRun(rep, 30, SIGKILL, [&] { return fs::exists(rep / "report.log"); });
  EXPECT_EQ(c.status.status, "running");
  EXPECT_TRUE(waitFor([&] { return processesMentioning(rep.string()).empty(); }, 5s));
  expectRefused(rep, tmp.path());
}

TEST(Interrupt, SigtermEarlyAndAnUninterruptedRun) {
  test::TempDir tmp("interrupt");
  const fs::path early = tmp.path() / "early";
  const Killed a =
      killRun(early, 300, SIGTERM, [] { return std::this_thread::sleep_for(100ms), true; });
  EXPECT_EQ(a.exit_code, 143) << a.log;
  EXPECT_TRUE(!fs::exists(early) || a.status.status == "interrupted") << a.status.status;
  EXPECT_TRUE(tmpFiles(early).empty());

  const fs::path done = tmp.path() / "done";
  std::string out;
  ASSERT_EQ(runCli({"run", "smoke", "--method", "conf", "--frames", "10", "--out", done.string(),
                    "--quiet", "--no-report"},
                   tmp.path() / "d.log", out),
            0)
      << out;
  EXPECT_EQ(driver::runFolderStatus(done).status, "complete");
  EXPECT_TRUE(tmpFiles(done).empty());
}

}  // namespace
}  // namespace slammot
