#include <taugait/process/child_process.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>
#include <thread>

extern char** environ;

namespace taugait::process {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const SpawnOptions& o) {
  if (argv.empty()) throw std::invalid_argument("a child process needs at least its name (argv[0])");
  std::vector<std::string> args = argv;
  std::vector<char*> a;
  a.reserve(args.size() + 1);
  for (auto& s : args) a.push_back(s.data());
  a.push_back(nullptr);
  const std::string name = o.program.empty() ? "`" + argv[0] + "` (this executable)" : o.program;
  // The log is opened here, not in the child, so that a log that cannot be written (a read-only
  // file system, a full disk, a missing directory) is named instead of reported as a failed start.
  int log_fd = -1;
  if (!o.log.empty()) {
    log_fd = ::open(o.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) {
      const int err = errno;
      throw SpawnError("cannot start " + name + ": its log '" + o.log +
                           "' cannot be written: " + std::generic_category().message(err),
                       err);
    }
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (log_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  if (o.silence_stderr) posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  short flags = POSIX_SPAWN_SETSIGMASK;
  if (o.own_process_group) {
    posix_spawnattr_setpgroup(&attr, 0);
    flags |= POSIX_SPAWN_SETPGROUP;
  }
  posix_spawnattr_setflags(&attr, flags);
  pid_t pid = -1;
  const int rc = o.program.empty() ? posix_spawn(&pid, "/proc/self/exe", &actions, &attr, a.data(), environ)
                                   : posix_spawnp(&pid, o.program.c_str(), &actions, &attr, a.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (log_fd >= 0) ::close(log_fd);
  if (rc != 0) throw SpawnError("cannot start " + name + ": " + std::generic_category().message(rc), rc);
  pid_ = pid;
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0 || !running()) return;
  terminate();
  if (wait(5000) < 0) {
    kill();
    (void)wait();
  }
}

bool ChildProcess::running() {
  if (pid_ <= 0 || status_ >= 0) return false;
  int st = 0;
  if (waitpid(pid_, &st, WNOHANG) == pid_) {
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return false;
  }
  return true;
}

void ChildProcess::terminate() {
  if (pid_ > 0 && status_ < 0) ::kill(pid_, SIGTERM);
}

void ChildProcess::kill() {
  if (pid_ > 0 && status_ < 0) ::kill(pid_, SIGKILL);
}

int ChildProcess::wait(int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (running()) {
    if (timeout_ms >= 0 && std::chrono::steady_clock::now() >= end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status_;
}

int run_to_completion(const std::vector<std::string>& argv, const SpawnOptions& options) {
  ChildProcess child(argv, options);
  return child.wait();
}

}  // namespace taugait::process
