#include <taugait/process/run_supervisor.hpp>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace taugait::process {

namespace {
// SIGTERM to all, then each waited for until one deadline for the kind (`timeout_ms` from now),
// so n slow processes cost one timeout, not n; those still running then are killed (status -1).
template <class Each>
void stop_all(const std::vector<Process*>& processes, int timeout_ms, Each&& on_status) {
  using Clock = std::chrono::steady_clock;
  for (Process* p : processes) p->terminate();
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (Process* p : processes) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    const int status = p->wait(static_cast<int>(std::max<long long>(0, left)));
    if (status < 0) {
      p->kill();
      (void)p->wait(1000);
    }
    on_status(p, status);
  }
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
  std::map<std::string, int> statuses;
  std::vector<Process*> services;
  for (auto& [name, p] : services_) services.push_back(p.get());
  stop_all(services, timeouts_.service_ms, [&](Process* p, int status) {
    for (auto& [name, q] : services_)
      if (q.get() == p) statuses[name] = status;
  });
  services_.clear();
  std::vector<Process*> workers;
  for (auto& p : workers_) workers.push_back(p.get());
  stop_all(workers, timeouts_.worker_ms, [](Process*, int) {});
  workers_.clear();
  return statuses;
}

}  // namespace taugait::process
