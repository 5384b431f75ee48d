// The processes of an evolution or a study, supervised: workers, and services that are started
// when asked (one per run), each service's exit seen once, and everything stopped in order when
// the job ends or is interrupted: the services first (they write their last generation), then the
// workers. Each kind is sent SIGTERM together, waited for up to its timeout, and what is still
// running then is killed. Processes are started through a Launcher, so unit tests drive the
// supervisor with fakes.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace taugait::process {

// A started process as the supervisor sees it.
class Process {
 public:
  virtual ~Process() = default;
  virtual bool running() = 0;
  virtual void terminate() = 0;  // SIGTERM
  virtual void kill() = 0;       // SIGKILL
  // The exit status (128 + signal when killed); -1 if still running after `timeout_ms`.
  virtual int wait(int timeout_ms) = 0;
};

class Launcher {
 public:
  virtual ~Launcher() = default;
  // Starts `args` (SpawnError when it cannot).
  virtual std::unique_ptr<Process> start(const std::vector<std::string>& args) = 0;
};

struct StopTimeouts {
  int service_ms = 30000;  // a service finishing its generation's files
  int worker_ms = 10000;
};

struct ServiceExit {
  std::string name;
  int status = 0;
};

class RunSupervisor {
 public:
  explicit RunSupervisor(Launcher& launcher, StopTimeouts timeouts = {});
  ~RunSupervisor();  // stop()
  RunSupervisor(const RunSupervisor&) = delete;
  RunSupervisor& operator=(const RunSupervisor&) = delete;

  void start_worker(const std::vector<std::string>& args);
  // std::invalid_argument when a service of that name is still running.
  void start_service(const std::string& name, const std::vector<std::string>& args);
  // The services that exited since the last call, with their status, in name order. Each exit is
  // reported once; the service is then forgotten.
  std::vector<ServiceExit> take_exits();
  std::size_t services_running() const { return services_.size(); }
  std::size_t workers() const { return workers_.size(); }

  // Stops the services, then the workers (see above). Returns each service's status as stop()
  // found it: its exit status, or -1 when it had to be killed. Idempotent.
  std::map<std::string, int> stop();

 private:
  Launcher& launcher_;
  StopTimeouts timeouts_;
  std::map<std::string, std::unique_ptr<Process>> services_;
  std::vector<std::unique_ptr<Process>> workers_;
};

}  // namespace taugait::process
