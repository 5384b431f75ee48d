// Child processes of `taugait evolve` / `taugait run`: this same executable with other
// arguments, in the same network namespace, with the caller's environment.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <taugait/dds/options.hpp>
#include <taugait/process/child_process.hpp>
#include <taugait/process/run_supervisor.hpp>

namespace taugait::cli {

// The command-line options that put a child on the same DDS profile and domain as `dds`.
inline std::vector<std::string> dds_arguments(const dds::DdsOptions& dds) {
  return dds::command_line_arguments(dds);
}

// A `taugait` child: this executable with `args`, in its own process group; stdout and stderr go
// to `log` (appended) unless it is empty. Stopped (SIGTERM, then SIGKILL after 5 s) when it goes.
class Child : public process::ChildProcess {
 public:
  explicit Child(const std::vector<std::string>& args, const std::string& log = "");
};

// `--record FILE` of the bridge: a `taugait record -o FILE` child (every topic with a
// ROS 2 type name) for as long as this object lives. Its destructor SIGTERMs the recorder, which
// then writes the file's summary, and waits for it.
class SessionRecording {
 public:
  // std::invalid_argument naming `file` when it could not be written (no such directory, not a
  // directory, not writable), so that a session never runs unrecorded when a recording was asked for.
  static void check_target(const std::string& file);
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

// The arguments of `count` `taugait worker` children on `dds`'s profile and domain, with ids
// <prefix>-<pid>-<k>.
std::vector<std::vector<std::string>> worker_arguments(unsigned count, const std::string& id_prefix,
                                                       const dds::DdsOptions& dds, const std::string& config_dir);

// The real launcher of a RunSupervisor: `taugait` children (as Child) logging to `log`.
class ChildLauncher : public process::Launcher {
 public:
  explicit ChildLauncher(std::string log) : log_(std::move(log)) {}
  std::unique_ptr<process::Process> start(const std::vector<std::string>& args) override;

 private:
  std::string log_;
};

}  // namespace taugait::cli
