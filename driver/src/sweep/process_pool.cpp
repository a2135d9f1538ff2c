#include "driver/sweep/process_pool.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <map>
#include <stdexcept>
#include <thread>

#include "driver/run/stop_signal.hpp"

extern char** environ;

namespace slammot::driver {
namespace {

/// fork + exec, the child in its own process group (so ending it ends its own children too) and
/// sent SIGTERM should this process die, even by SIGKILL (PR_SET_PDEATHSIG). Between fork and
/// exec the child calls async-signal-safe functions only.
pid_t spawn(const ProcessSpec& spec) {
  if (spec.log_path.has_parent_path())
    std::filesystem::create_directories(spec.log_path.parent_path());
  std::vector<char*> argv;
  for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const char* log = spec.log_path.c_str();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) {
    if (pid > 0) ::setpgid(pid, pid);  // also here: no race with an early kill(-pid)
    return pid;
  }
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(SIGINT, &dfl, nullptr);
  ::sigaction(SIGTERM, &dfl, nullptr);
  const int out = ::open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int in = ::open("/dev/null", O_RDONLY);
  if (out < 0 || in < 0) ::_exit(127);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(out, STDERR_FILENO);
  ::dup2(in, STDIN_FILENO);
  ::execve(argv[0], argv.data(), environ);
  ::_exit(127);
}

int exitStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

/// A stop signal arrived: SIGTERM to every running child's group, SIGKILL to those still there
/// after the grace period, all reaped.
void stopAll(std::map<pid_t, std::size_t>& running) {
  for (const auto& [pid, i] : running)
    if (pid > 0) ::kill(-pid, SIGTERM);  // pid > 0 always; kill(-(-1)) would reach every process
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!running.empty()) {
    for (auto it = running.begin(); it != running.end();) {
      int st = 0;
      it = ::waitpid(it->first, &st, WNOHANG) == it->first ? running.erase(it) : std::next(it);
    }
    if (running.empty()) break;
    if (std::chrono::steady_clock::now() > deadline) {
      for (const auto& [pid, i] : running)
        if (pid > 0) ::kill(-pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

std::vector<int> runProcessPool(const std::vector<ProcessSpec>& specs, int jobs,
                                const PoolProgressFn& progress) {
  if (jobs < 1) throw std::invalid_argument("--jobs must be at least 1");
  std::vector<int> status(specs.size(), 127);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  int finished = 0, failed = 0;
  const int total = static_cast<int>(specs.size());
  auto done = [&](std::size_t i, int code) {
    status[i] = code;
    ++finished;
    if (code != 0) ++failed;
    if (progress) progress(finished, total, failed);
  };
  // Polls rather than blocks in waitpid, so that a stop signal is seen within a few ms.
  while (next < specs.size() || !running.empty()) {
    if (stopSignal() != 0) {
      stopAll(running);
      throwIfStopped();
    }
    while (next < specs.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = specs[next].argv.empty() ? -1 : spawn(specs[next]);
      if (pid < 0) {
        done(next, 127);
      } else {
        running[pid] = next;
      }
      ++next;
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int st = 0;
      const pid_t r = ::waitpid(it->first, &st, WNOHANG);
      if (r < 0 && errno != EINTR) throw std::runtime_error("waitpid failed while running jobs");
      if (r != it->first) {
        ++it;
        continue;
      }
      done(it->second, exitStatus(st));
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status;
}

}  // namespace slammot::driver
