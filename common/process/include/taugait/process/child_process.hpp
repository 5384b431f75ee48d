// A child process, started with posix_spawn in the caller's environment and network namespace.
// Its signal mask is cleared (a parent that blocks SIGINT/SIGTERM for its shutdown handler must
// not pass that on), and it is stopped (SIGTERM, then SIGKILL after 5 s) when its owner goes.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/errors/errors.hpp>

namespace taugait::process {

struct SpawnOptions {
  std::string program;          // a path, or a name looked up in PATH; empty: this executable (/proc/self/exe)
  std::string log;              // stdout and stderr appended to this file; empty: the parent's
  bool silence_stderr = false;  // stderr to /dev/null (a tool's own warnings are not ours to show)
  // Its own process group: a Ctrl-C in the terminal reaches the parent only, which then stops
  // its children once (with the terminal's signal too, a child's second signal made it _exit).
  bool own_process_group = false;
};

// The program could not be started; `code` is the errno (ENOENT: not installed).
class SpawnError : public Unavailable {
 public:
  SpawnError(const std::string& what, int error_number) : Unavailable(what), code(error_number) {}
  int code;
};

class ChildProcess {
 public:
  // argv[0] is the name ps shows; the program is options.program (or this executable).
  explicit ChildProcess(const std::vector<std::string>& argv, const SpawnOptions& options = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_), status_(other.status_) { other.pid_ = -1; }
  ChildProcess& operator=(ChildProcess&&) = delete;

  int pid() const { return pid_; }
  bool running();
  void terminate();  // SIGTERM
  void kill();       // SIGKILL
  // The exit status (128 + signal when killed); -1 if still running after `timeout_ms` (< 0: no limit).
  [[nodiscard]] int wait(int timeout_ms = -1);

 private:
  int pid_ = -1;
  int status_ = -1;
};

// Runs `argv` to its end; its exit status (128 + signal). SpawnError if it cannot start.
[[nodiscard]] int run_to_completion(const std::vector<std::string>& argv, const SpawnOptions& options = {});

}  // namespace taugait::process
