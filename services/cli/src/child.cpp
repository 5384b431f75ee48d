#include <taugait/cli/child.hpp>

#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace taugait::cli {

std::vector<std::string> dds_arguments(const dds::DdsOptions& dds) {
  std::vector<std::string> args{"--dds-profile", dds.profile, "--domain", std::to_string(dds.domain)};
  if (dds.profiles_file) args.insert(args.end(), {"--dds-profiles", dds.profiles_file->string()});
  if (dds.type_information) args.push_back("--dds-type-information");
  // The same security directory; each child takes its own role.
  if (dds.security_dir) args.insert(args.end(), {"--security-dir", dds.security_dir->string()});
  return args;
}

std::vector<Child> start_workers(unsigned count, const std::string& id_prefix, const dds::DdsOptions& dds,
                                 const std::string& config_dir, const std::string& log) {
  std::vector<Child> workers;
  for (unsigned w = 0; w < count; ++w) {
    std::vector<std::string> args = dds_arguments(dds);
    args.insert(args.end(), {"worker", "--id", id_prefix + "-" + std::to_string(getpid()) + "-" + std::to_string(w)});
    if (!config_dir.empty()) args.insert(args.end(), {"--config-dir", config_dir});
    workers.emplace_back(args, log);
  }
  return workers;
}

Child::Child(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv{"taugait"};  // as ps shows it; the program is this executable
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> a;
  for (auto& s : argv) a.push_back(s.data());
  a.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);  // the parent blocks SIGINT/SIGTERM; children must not
  // Its own process group: a Ctrl-C in the terminal reaches the parent only, which then stops its
  // children once (with the terminal's signal too, a child's second signal made it _exit early).
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETPGROUP);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, &attr, a.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start a taugait child process");
  pid_ = pid;
}

Child::~Child() {
  if (pid_ <= 0 || !running()) return;
  terminate();
  if (wait(5000) < 0) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

bool Child::running() {
  if (pid_ <= 0 || status_ >= 0) return false;
  int st = 0;
  if (waitpid(pid_, &st, WNOHANG) == pid_) {
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return false;
  }
  return true;
}

void Child::terminate() {
  if (pid_ > 0 && status_ < 0) ::kill(pid_, SIGTERM);
}

int Child::wait(int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (running()) {
    if (timeout_ms >= 0 && std::chrono::steady_clock::now() >= end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status_;
}

SessionRecording::SessionRecording(const dds::DdsOptions& dds, const std::string& file) {
  if (file.empty()) return;
  std::vector<std::string> args = dds_arguments(dds);
  args.insert(args.end(), {"record", "-o", file});
  recorder_.emplace_back(args);
  // Give it a moment to come up, so the session's first samples are not lost to discovery.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

SessionRecording::~SessionRecording() {
  for (auto& r : recorder_) {
    r.terminate();
    if (r.wait(10000) != 0) spdlog::warn("the session recorder did not finish cleanly");
  }
}

SessionView::SessionView(const dds::DdsOptions& dds, int port) {
  if (port < 0) return;
  std::vector<std::string> args = dds_arguments(dds);
  args.insert(args.end(), {"view", "--port", std::to_string(port)});
  view_.emplace_back(args);
  // Until its port accepts a connection: the page and its stream are then there to be opened.
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  for (int i = 0; i < 200 && view_.front().running(); ++i) {
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const bool up = fd >= 0 && connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    if (fd >= 0) close(fd);
    if (up) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  spdlog::warn("the view did not come up on 127.0.0.1:{}", port);
}

SessionView::~SessionView() {
  for (auto& v : view_) {
    v.terminate();
    v.wait(10000);
  }
}

}  // namespace taugait::cli
