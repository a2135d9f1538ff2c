#include "eval/sweep/process_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <map>
#include <stdexcept>

extern char** environ;

namespace slammot::eval {
namespace {

pid_t spawn(const ProcessSpec& spec) {
  if (spec.log_path.has_parent_path()) std::filesystem::create_directories(spec.log_path.parent_path());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, spec.log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

int exitStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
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
  while (next < specs.size() || !running.empty()) {
    while (next < specs.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = specs[next].argv.empty() ? -1 : spawn(specs[next]);
      if (pid < 0) {
        done(next, 127);
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (running.empty()) continue;
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("waitpid failed while running sweep jobs");
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    done(it->second, exitStatus(st));
    running.erase(it);
  }
  return status;
}

}  // namespace slammot::eval
