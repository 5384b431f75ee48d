// The core of `taugait view`, free of DDS and HTTP: the newest robot state, the run's progress and
// its champion go in (from the DDS take loop, or a test); the page's server-sent events come out.
// Only the newest state is kept: a page that reads slower than the robot publishes skips states,
// it never makes anything queue.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <taugait/msg/joint.h>
#include <taugait/msg/odometry.h>
#include <taugait/msg/run.h>

namespace taugait::view {

// What one stream has already sent: a version per kind of event.
struct StreamCursor {
  std::uint64_t state = 0, progress = 0, champion = 0;
};

// One server-sent event: its name ("state", "progress", "champion") and one line of strict JSON.
struct StreamEvent {
  std::string name;
  std::string data;
};

class ViewModel {
 public:
  // Each replaces the newest value of its kind.
  void set_joint_state(const msg::JointState& s);
  void set_odometry(const msg::Odometry& o);
  void set_command(const msg::JointCommand& c);
  // Appends a generation to the fitness history; another run_id starts a new history.
  void add_progress(const msg::RunProgress& p);
  void set_champion(const msg::Champion& c);

  // The events newer than `cursor`, at most one of each kind, each the newest; advances `cursor`.
  // Waits up to `timeout` for one; empty on timeout or after stop().
  //   state:    {"joint_state": {...}|null, "odometry": {...}|null, "command": {...}|null}
  //   progress: {"run_id", "method", "generations", "history": [{"generation", "best", "mean",
  //              "best_ever", "species"}...]}
  //   champion: {"run_id", "generation", "fitness", "fitness_distance", "fitness_frequency", "distance"}
  std::vector<StreamEvent> next(StreamCursor& cursor, std::chrono::milliseconds timeout);

  // Wakes every waiting next(); later calls return at once, empty.
  void stop();
  bool stopped() const;

  // How many values of each kind came in (the state counts joint_state, odometry and command).
  std::uint64_t state_updates() const;

  // The largest fitness history kept (older generations are dropped first).
  static constexpr std::size_t kMaxHistory = 100000;

 private:
  // Puts `value` into `slot`, bumps `version` and wakes the streams.
  template <class T>
  void replace(std::optional<T>& slot, const T& value, std::uint64_t& version) {
    {
      std::lock_guard lock(mutex_);
      slot = value;
      ++version;
    }
    changed_.notify_all();
  }

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool stopped_ = false;
  std::uint64_t state_version_ = 0, progress_version_ = 0, champion_version_ = 0;
  std::optional<msg::JointState> joint_state_;
  std::optional<msg::Odometry> odometry_;
  std::optional<msg::JointCommand> command_;
  std::vector<msg::RunProgress> history_;  // this run's generations; back() is the newest
  std::optional<msg::Champion> champion_;
};

}  // namespace taugait::view
