#include <taugait/cli/child.hpp>

#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace taugait::cli {

std::vector<std::vector<std::string>> worker_arguments(unsigned count, const std::string& id_prefix,
                                                       const dds::DdsOptions& dds, const std::string& config_dir) {
  std::vector<std::vector<std::string>> workers;
  for (unsigned w = 0; w < count; ++w) {
    std::vector<std::string> args = dds_arguments(dds);
    args.insert(args.end(), {"worker", "--id", id_prefix + "-" + std::to_string(getpid()) + "-" + std::to_string(w)});
    if (!config_dir.empty()) args.insert(args.end(), {"--config-dir", config_dir});
    workers.push_back(std::move(args));
  }
  return workers;
}

namespace {
class ChildAsProcess : public process::Process {
 public:
  ChildAsProcess(const std::vector<std::string>& args, const std::string& log) : child_(args, log) {}
  bool running() override { return child_.running(); }
  void terminate() override { child_.terminate(); }
  void kill() override { child_.kill(); }
  int wait(int timeout_ms) override { return child_.wait(timeout_ms); }

 private:
  Child child_;
};
}  // namespace

std::unique_ptr<process::Process> ChildLauncher::start(const std::vector<std::string>& args) {
  return std::make_unique<ChildAsProcess>(args, log_);
}

namespace {
process::SpawnOptions own_group(const std::string& log) {
  process::SpawnOptions o;
  o.log = log;
  o.own_process_group = true;
  return o;
}
std::vector<std::string> named(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"taugait"};  // as ps shows it; the program is this executable
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}
}  // namespace

Child::Child(const std::vector<std::string>& args, const std::string& log)
    : process::ChildProcess(named(args), own_group(log)) {}

void SessionRecording::check_target(const std::string& file) {
  if (file.empty()) return;
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(file).parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument("--record " + file + ": the directory '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::invalid_argument("--record " + file + ": the directory '" + dir.string() +
                                "' is not writable: " + std::generic_category().message(errno));
  if (fs::is_directory(file, ec)) throw std::invalid_argument("--record " + file + " is a directory");
}

SessionRecording::SessionRecording(const dds::DdsOptions& dds, const std::string& file) {
  if (file.empty()) return;
  check_target(file);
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
    if (v.wait(10000) < 0) spdlog::warn("the session view did not stop within 10 s");
  }
}

}  // namespace taugait::cli
