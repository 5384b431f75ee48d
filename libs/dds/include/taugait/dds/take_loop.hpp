// A WaitSet-driven loop that drains readers on the owner's thread. Listener threads never run
// user code; this loop does. It stops on stop(), or on SIGINT/SIGTERM when Shutdown is installed.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <taugait/dds/endpoint.hpp>

namespace taugait::dds {

class TakeLoop {
 public:
  TakeLoop();
  ~TakeLoop();
  TakeLoop(const TakeLoop&) = delete;
  TakeLoop& operator=(const TakeLoop&) = delete;

  // `drain` is called whenever `reader` has data; it should take until nothing is left
  // (a wake-up can cover many samples, or none).
  void add(ReaderEndpoint& reader, std::function<void()> drain);

  // Waits up to `timeout` and dispatches what became ready. False once stopped.
  bool run_once(std::chrono::nanoseconds timeout);
  // Dispatches until stopped; `idle` (optional) runs after every wake-up or timeout.
  void run(std::chrono::milliseconds tick = std::chrono::milliseconds(100), const std::function<void()>& idle = {});
  // Thread-safe; wakes the loop.
  void stop();
  bool stopped() const { return stopped_.load(); }

 private:
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::GuardCondition stop_guard_;
  struct Entry {
    ReaderEndpoint* reader;
    std::function<void()> drain;
  };
  std::vector<Entry> entries_;
  std::atomic<bool> stopped_{false};
  int shutdown_handle_ = 0;
};

}  // namespace taugait::dds
