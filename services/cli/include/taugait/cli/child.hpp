// Child processes of `taugait evolve` / `taugait run`: this same executable with other
// arguments, in the same network namespace, with the caller's environment.
#pragma once

#include <string>
#include <vector>

#include <taugait/dds/options.hpp>

namespace taugait::cli {

// The command-line options that put a child on the same DDS profile and domain as `dds`.
std::vector<std::string> dds_arguments(const dds::DdsOptions& dds);

class Child {
 public:
  // Runs /proc/self/exe with `args`; stdout and stderr go to `log` (appended) unless it is empty.
  Child(const std::vector<std::string>& args, const std::string& log = "");
  ~Child();  // SIGTERM, then SIGKILL after 5 s, if still running
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  Child(Child&& other) noexcept : pid_(other.pid_), status_(other.status_) { other.pid_ = -1; }

  int pid() const { return pid_; }
  bool running();
  void terminate();  // SIGTERM
  // Waits for the exit (or 128 + signal); -1 if still running after `timeout_ms`.
  int wait(int timeout_ms = -1);

 private:
  int pid_ = -1;
  int status_ = -1;
};

// `--record FILE` of the bridge: a `taugait record -o FILE` child (every topic with a
// ROS 2 type name) for as long as this object lives. Its destructor SIGTERMs the recorder, which
// then writes the file's summary, and waits for it.
class SessionRecording {
 public:
  SessionRecording(const dds::DdsOptions& dds, const std::string& file);  // empty file: no recording
  ~SessionRecording();
  SessionRecording(const SessionRecording&) = delete;
  SessionRecording& operator=(const SessionRecording&) = delete;

 private:
  std::vector<Child> recorder_;  // zero or one
};

// `run --view`: a `taugait view` child on 127.0.0.1:`port` (it prints its URL) for as long as
// this object lives; the constructor returns once the page can be loaded (or after 10 s).
class SessionView {
 public:
  SessionView(const dds::DdsOptions& dds, int port);  // port < 0: no view
  ~SessionView();
  SessionView(const SessionView&) = delete;
  SessionView& operator=(const SessionView&) = delete;
  bool running() { return !view_.empty() && view_.front().running(); }

 private:
  std::vector<Child> view_;  // zero or one
};

// `count` `taugait worker` children on `dds`'s profile and domain, with ids <prefix>-<pid>-<k>,
// logging to `log`.
std::vector<Child> start_workers(unsigned count, const std::string& id_prefix, const dds::DdsOptions& dds,
                                 const std::string& config_dir, const std::string& log);

}  // namespace taugait::cli
