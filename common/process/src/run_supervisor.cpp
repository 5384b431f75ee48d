#include <taugait/process/run_supervisor.hpp>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace taugait::process {

namespace {
// SIGTERM to all, then each waited for until one deadline for the kind (`timeout_ms` from now),
// so n slow processes cost one timeout, not n; those still running then are killed. Each one's
// status, in order (-1: killed).
std::vector<int> stop_all(const std::vector<Process*>& processes, int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  for (Process* p : processes) p->terminate();
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::vector<int> statuses;
  for (Process* p : processes) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    const int status = p->wait(static_cast<int>(std::max<long long>(0, left)));
    if (status < 0) {
      p->kill();
      (void)p->wait(1000);
    }
    statuses.push_back(status);
  }
  return statuses;
}
}  // namespace

RunSupervisor::RunSupervisor(Launcher& launcher, StopTimeouts timeouts) : launcher_(launcher), timeouts_(timeouts) {}

RunSupervisor::~RunSupervisor() {
  stop();
}

void RunSupervisor::start_worker(const std::vector<std::string>& args) {
  workers_.push_back(launcher_.start(args));
}

void RunSupervisor::start_service(const std::string& name, const std::vector<std::string>& args) {
  if (services_.count(name)) throw std::invalid_argument("the service of run '" + name + "' is still running");
  services_[name] = launcher_.start(args);
}

std::vector<ServiceExit> RunSupervisor::take_exits() {
  std::vector<ServiceExit> exits;
  for (auto it = services_.begin(); it != services_.end();) {
    if (it->second->running()) {
      ++it;
      continue;
    }
    exits.push_back({it->first, it->second->wait(0)});
    it = services_.erase(it);
  }
  return exits;
}

std::map<std::string, int> RunSupervisor::stop() {
  std::vector<Process*> services, workers;
  for (auto& [name, p] : services_) services.push_back(p.get());
  for (auto& p : workers_) workers.push_back(p.get());
  const std::vector<int> service_statuses = stop_all(services, timeouts_.service_ms);
  std::map<std::string, int> statuses;
  std::size_t i = 0;
  for (const auto& [name, p] : services_) statuses[name] = service_statuses[i++];
  services_.clear();
  (void)stop_all(workers, timeouts_.worker_ms);
  workers_.clear();
  return statuses;
}

}  // namespace taugait::process
