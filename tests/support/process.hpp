// A child process with captured stdout and stderr, for tests that drive the taugait binary the
// way a user would.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace taugait::test {

class Process {
 public:
  // Starts `argv` (argv[0] is the program path); `env` entries "K=V" are added to the
  // inherited environment.
  explicit Process(std::vector<std::string> argv, std::vector<std::string> env = {});
  // The same, with the child's stdin a pipe that write_stdin() feeds (otherwise it inherits ours).
  struct WithStdin {};
  Process(WithStdin, std::vector<std::string> argv, std::vector<std::string> env = {});
  ~Process();  // SIGTERMs a child still running (SIGKILL after 5 s)
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  int pid() const { return pid_; }
  // Writes all of `text` to the child's stdin (a WithStdin process); false when it is closed.
  bool write_stdin(const std::string& text);
  // Closes the child's stdin (a WithStdin process): it reads end of input.
  void close_stdin();
  void signal(int sig) const;
  // Exit status (or 128 + signal), or nullopt if it has not ended within `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  // Reads output until `needle` appears in stdout (true) or `timeout` passes / the child ends.
  bool wait_for_stdout(const std::string& needle, std::chrono::milliseconds timeout);
  // The same for stderr (where the taugait binary logs).
  bool wait_for_stderr(const std::string& needle, std::chrono::milliseconds timeout);
  const std::string& out();  // stdout so far
  const std::string& err();  // stderr so far

 private:
  void pump(std::chrono::milliseconds timeout);
  bool wait_for(const std::string& stream, const std::string& needle, std::chrono::milliseconds timeout);
  void start(std::vector<std::string> argv, std::vector<std::string> env, bool pipe_stdin);
  int pid_ = -1;
  int in_fd_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::string out_, err_;
  std::optional<int> status_;
};

// Path of the taugait executable under test.
inline std::string taugait_bin() {
  return TAUGAIT_BIN;
}

}  // namespace taugait::test
