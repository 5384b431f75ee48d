// Clean shutdown on SIGINT/SIGTERM. The signals are blocked in every thread and received by one
// dedicated thread with sigwait(), so handlers run as ordinary code (they may lock, log, wake
// WaitSets) instead of in async-signal context. A second signal ends the process at once, unless
// it comes within kRepeatedSignal of the first: then it is the same request delivered twice.
#pragma once

#include <chrono>
#include <functional>
#include <stdexcept>

namespace taugait::dds {

// Thrown by work that a shutdown request cut short (an evaluation mid-generation): not an error
// of the input, so callers stop cleanly and keep what is finished.
struct ShutdownRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How long a clean stop may take after the first signal before the process leaves regardless
// (evolve waits up to 30 s for its service, then 10 s for its workers).
inline constexpr std::chrono::seconds kShutdownGrace{60};
// A signal this soon after the first is not a second request: Slurm's scancel signals every
// process of a job, and a job script forwards the same signal to its own children.
inline constexpr std::chrono::milliseconds kRepeatedSignal{1000};

class Shutdown {
 public:
  // Installs the signal thread (once). Call first thing in main(), before any other thread
  // starts, so that every thread inherits the blocked mask.
  static Shutdown& install();
  // The installed instance, or nullptr.
  static Shutdown* instance();

  bool requested() const;
  int signal_number() const;  // 0 when requested in code
  void request();

  // Registers a callback run once when shutdown is requested (on the requesting thread).
  // Returns a handle for remove(). Registering after the request runs it immediately.
  int on_request(std::function<void()> callback);
  void remove(int handle);

  // Waits until shutdown is requested or `timeout` passes; true when requested.
  bool wait_for(std::chrono::milliseconds timeout);

 private:
  Shutdown();
  struct State;
  State* state_;
};

}  // namespace taugait::dds
